#pragma once
// A small document model rendered both to Markdown and to self-contained HTML (images embedded
// as data URIs), so the two reports always say the same thing.

#include <filesystem>
#include <string>
#include <vector>

namespace pedilab {

class Document {
 public:
  void heading(int level, std::string text);
  void paragraph(std::string text);
  void list(std::vector<std::string> items);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  void code(std::string text);
  void image(std::filesystem::path relative_png, std::string caption);

  bool empty() const { return blocks_.empty(); }

  // Appends another document's blocks.
  static void append(Document& to, const Document& from);

  std::string markdown() const;
  // Images are read from `base` / relative path and embedded.
  std::string html(const std::filesystem::path& base, const std::string& title) const;

 private:
  enum class Kind { Heading, Paragraph, List, Table, Code, Image };
  struct Block {
    Kind kind;
    int level = 0;
    std::string text;
    std::vector<std::string> items;  // list items or table header
    std::vector<std::vector<std::string>> rows;
    std::filesystem::path image;
  };
  std::vector<Block> blocks_;
};

std::string base64(const std::string& bytes);

}  // namespace pedilab
