#include "reports/report/document.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace pedilab {

namespace {

std::string escape_html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string escape_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// A cell wholly in **...** (a table's best value) is bold, as Markdown shows it.
std::string html_cell(const std::string& s) {
  if (s.size() > 4 && s.starts_with("**") && s.ends_with("**")) {
    return "<strong>" + escape_html(s.substr(2, s.size() - 4)) + "</strong>";
  }
  return escape_html(s);
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto n = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                   static_cast<unsigned char>(bytes[i + 2]);
    out += {table[(n >> 18) & 63], table[(n >> 12) & 63], table[(n >> 6) & 63], table[n & 63]};
  }
  if (i + 1 == bytes.size()) {
    const auto n = static_cast<unsigned char>(bytes[i]) << 16;
    out += {table[(n >> 18) & 63], table[(n >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const auto n = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {table[(n >> 18) & 63], table[(n >> 12) & 63], table[(n >> 6) & 63], '='};
  }
  return out;
}

void Document::heading(int level, std::string text) { blocks_.push_back({Kind::Heading, level, std::move(text), {}, {}, {}}); }
void Document::paragraph(std::string text) { blocks_.push_back({Kind::Paragraph, 0, std::move(text), {}, {}, {}}); }
void Document::list(std::vector<std::string> items) { blocks_.push_back({Kind::List, 0, {}, std::move(items), {}, {}}); }
void Document::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  blocks_.push_back({Kind::Table, 0, {}, std::move(header), std::move(rows), {}});
}
void Document::code(std::string text) { blocks_.push_back({Kind::Code, 0, std::move(text), {}, {}, {}}); }
void Document::image(std::filesystem::path relative_png, std::string caption) {
  blocks_.push_back({Kind::Image, 0, std::move(caption), {}, {}, std::move(relative_png)});
}

void Document::append(Document& to, const Document& from) {
  to.blocks_.insert(to.blocks_.end(), from.blocks_.begin(), from.blocks_.end());
}

std::string Document::markdown() const {
  std::string out;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Kind::Heading: out += std::string(static_cast<std::size_t>(b.level), '#') + " " + b.text + "\n\n"; break;
      case Kind::Paragraph: out += b.text + "\n\n"; break;
      case Kind::List:
        for (const auto& item : b.items) out += "- " + item + "\n";
        out += "\n";
        break;
      case Kind::Table: {
        std::vector<std::string> header;
        for (const auto& h : b.items) header.push_back(escape_cell(h));
        out += "| " + fmt::format("{}", fmt::join(header, " | ")) + " |\n|";
        for (std::size_t i = 0; i < b.items.size(); ++i) out += "---|";
        out += "\n";
        for (const auto& row : b.rows) {
          std::vector<std::string> cells;
          for (const auto& c : row) cells.push_back(escape_cell(c));
          out += "| " + fmt::format("{}", fmt::join(cells, " | ")) + " |\n";
        }
        out += "\n";
        break;
      }
      case Kind::Code: out += "```\n" + b.text + (b.text.ends_with("\n") ? "" : "\n") + "```\n\n"; break;
      case Kind::Image: out += fmt::format("![{}]({})\n\n*{}*\n\n", b.text, b.image.string(), b.text); break;
    }
  }
  return out;
}

std::string Document::html(const std::filesystem::path& base, const std::string& title) const {
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title>\n<style>\n"
      "body {{ font-family: sans-serif; max-width: 1200px; margin: 2em auto; line-height: 1.4; }}\n"
      "table {{ border-collapse: collapse; margin: 1em 0; font-size: 90%; }}\n"
      "th, td {{ border: 1px solid #bbb; padding: 3px 8px; text-align: right; }}\n"
      "th {{ background: #eee; }} td:first-child, th:first-child {{ text-align: left; }}\n"
      "pre {{ background: #f6f6f6; padding: 1em; overflow-x: auto; }}\n"
      "figure {{ margin: 1em 0; }} img {{ max-width: 100%; }} figcaption {{ font-style: italic; }}\n"
      "</style></head><body>\n",
      escape_html(title));
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Kind::Heading: out += fmt::format("<h{0}>{1}</h{0}>\n", b.level, escape_html(b.text)); break;
      case Kind::Paragraph: out += "<p>" + escape_html(b.text) + "</p>\n"; break;
      case Kind::List:
        out += "<ul>\n";
        for (const auto& item : b.items) out += "<li>" + escape_html(item) + "</li>\n";
        out += "</ul>\n";
        break;
      case Kind::Table:
        out += "<table>\n<tr>";
        for (const auto& h : b.items) out += "<th>" + escape_html(h) + "</th>";
        out += "</tr>\n";
        for (const auto& row : b.rows) {
          out += "<tr>";
          for (const auto& c : row) out += "<td>" + html_cell(c) + "</td>";
          out += "</tr>\n";
        }
        out += "</table>\n";
        break;
      case Kind::Code: out += "<pre>" + escape_html(b.text) + "</pre>\n"; break;
      case Kind::Image: {
        std::ifstream in(base / b.image, std::ios::binary);
        std::stringstream bytes;
        bytes << in.rdbuf();
        out += fmt::format("<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{0}</figcaption></figure>\n",
                           escape_html(b.text), base64(bytes.str()));
        break;
      }
    }
  }
  out += "</body></html>\n";
  return out;
}

}  // namespace pedilab
