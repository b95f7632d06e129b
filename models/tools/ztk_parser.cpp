// Parser of the RoKi ZTK text format: [section] headers, "key: value" lines, { } blocks, % comments.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <charconv>
#include <map>
#include <string_view>

#include <Eigen/LU>

#include <fmt/format.h>

#include "models/tools/ztk_model.hpp"

namespace pedilab::ztk {

const Shape* Chain::find_shape(const std::string& shape_name) const {
  for (const Shape& s : shapes) {
    if (s.name == shape_name) return &s;
  }
  return nullptr;
}

const Link* Chain::find_link(const std::string& link_name) const {
  for (const Link& l : links) {
    if (l.name == link_name) return &l;
  }
  return nullptr;
}

namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split_tokens(std::string_view s) {
  std::vector<std::string> out;
  std::string current;
  for (char c : s) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\r') {
      if (!current.empty()) out.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) out.push_back(std::move(current));
  return out;
}

// "identifier:" (blanks allowed before the colon) at the start of a line.
bool starts_with_key(std::string_view text) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) return false;
  const std::string_view key = trim(text.substr(0, colon));
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// One "key: value" field, a block's tokens gathered across lines.
struct Field {
  std::string key;
  int line = 0;
  std::vector<std::string> tokens;
  bool block = false;
  bool block_closed = true;  // false: a block that ran into the next key or section
};

struct Section {
  std::string tag;
  int line = 0;
  std::vector<Field> fields;
};

class Tokenizer {
 public:
  Tokenizer(std::istream& in, std::string file) : file_(std::move(file)) {
    std::string raw;
    while (std::getline(in, raw)) {
      const auto percent = raw.find('%');
      if (percent != std::string::npos) raw.erase(percent);
      lines_.emplace_back(trim(raw));
    }
  }

  std::vector<Section> sections() {
    std::vector<Section> out;
    std::size_t i = 0;
    while (i < lines_.size()) {
      const std::string& text = lines_[i];
      const int number = static_cast<int>(i) + 1;
      if (text.empty()) {
        ++i;
      } else if (text.front() == '[') {
        if (text.back() != ']') throw ZtkError(fmt::format("{}:{}: unterminated section header '{}'", file_, number, text));
        out.push_back({text.substr(1, text.size() - 2), number, {}});
        ++i;
      } else if (starts_with_key(text)) {
        if (out.empty()) throw ZtkError(fmt::format("{}:{}: '{}' before any [section]", file_, number, text));
        out.back().fields.push_back(read_field(i));
      } else {
        throw ZtkError(fmt::format("{}:{}: expected 'key: value', got '{}'", file_, number, text));
      }
    }
    return out;
  }

 private:
  // Reads the field starting at lines_[i]; leaves i at the first line after it.
  Field read_field(std::size_t& i) {
    const std::string& text = lines_[i];
    const auto colon = text.find(':');
    Field f;
    f.key = std::string(trim(std::string_view(text).substr(0, colon)));
    f.line = static_cast<int>(i) + 1;
    std::string_view rest = trim(std::string_view(text).substr(colon + 1));
    ++i;
    if (rest.empty() || rest.front() != '{') {
      f.tokens = split_tokens(rest);
      return f;
    }
    f.block = true;
    rest.remove_prefix(1);
    while (true) {
      const auto close = rest.find('}');
      const auto part = split_tokens(rest.substr(0, close));
      f.tokens.insert(f.tokens.end(), part.begin(), part.end());
      if (close != std::string_view::npos) {
        if (!trim(rest.substr(close + 1)).empty()) {
          throw ZtkError(fmt::format("{}:{}: {}: text after the closing '}}'", file_, f.line, f.key));
        }
        return f;
      }
      if (i >= lines_.size() || starts_with_key(lines_[i]) ||
          (!lines_[i].empty() && lines_[i].front() == '[')) {
        f.block_closed = false;
        return f;
      }
      rest = lines_[i];
      ++i;
    }
  }

  std::string file_;
  std::vector<std::string> lines_;
};

class Interpreter {
 public:
  Interpreter(std::string file, std::vector<std::string>& warnings)
      : file_(std::move(file)), warnings_(warnings) {}

  Chain run(const std::vector<Section>& sections) {
    for (const Section& s : sections) {
      if (s.tag == "roki::chain") {
        read_chain_header(s);
      } else if (s.tag == "zeo::optic") {
        continue;  // rendering colours: not part of the dynamics model
      } else if (s.tag == "zeo::shape") {
        read_shape(s);
      } else if (s.tag == "roki::link") {
        read_link(s);
      } else if (s.tag == "roki::chain::init") {
        read_init(s);
      } else {
        throw ZtkError(fmt::format("{}:{}: unknown section [{}]", file_, s.line, s.tag));
      }
    }
    resolve_mirrors();
    validate();
    return std::move(chain_);
  }

 private:
  [[noreturn]] void fail(const Field& f, const std::string& reason) const {
    throw ZtkError(fmt::format("{}:{}: {}: {}", file_, f.line, f.key, reason));
  }

  double number(const Field& f, const std::string& token) const {
    double v = 0.0;
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, v);
    if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
      fail(f, fmt::format("'{}' is not a finite number", token));
    }
    return v;
  }

  const std::string& single(const Field& f) const {
    if (f.block || f.tokens.size() != 1) fail(f, "expected exactly one value");
    return f.tokens.front();
  }

  // A block of exactly `count` numbers; a missing '}' is repaired when all numbers are there.
  std::vector<double> numbers_block(const Field& f, std::size_t count) {
    if (!f.block) fail(f, "expected a { } block");
    if (f.tokens.size() != count) {
      fail(f, fmt::format("expected {} numbers, found {}{}", count, f.tokens.size(),
                          f.block_closed ? "" : " (and no closing '}')"));
    }
    if (!f.block_closed) {
      warnings_.push_back(fmt::format("{}:{}: {}: missing closing '}}'; the block ends after its {} "
                                      "numbers, at the next key",
                                      file_, f.line, f.key, count));
    }
    std::vector<double> out;
    for (const std::string& t : f.tokens) out.push_back(number(f, t));
    return out;
  }

  void once(std::map<std::string, int>& seen, const Field& f) const {
    if (seen[f.key]++ > 0) fail(f, "given twice");
  }

  void read_chain_header(const Section& s) {
    for (const Field& f : s.fields) {
      if (f.key != "name") fail(f, "unknown key in [roki::chain]");
      chain_.name = single(f);
    }
  }

  void read_shape(const Section& s) {
    Shape shape;
    shape.line = s.line;
    std::map<std::string, int> seen;
    for (const Field& f : s.fields) {
      if (f.key == "name") {
        once(seen, f);
        shape.name = single(f);
      } else if (f.key == "type") {
        once(seen, f);
        if (single(f) != "polyhedron") fail(f, fmt::format("unsupported shape type '{}' (polyhedron)", f.tokens[0]));
      } else if (f.key == "optic") {
        once(seen, f);
      } else if (f.key == "vert") {
        if (f.tokens.size() != 4) fail(f, "expected an index and three coordinates");
        if (number(f, f.tokens[0]) != static_cast<double>(shape.vertices.size())) {
          fail(f, fmt::format("vertex index {} out of sequence (expected {})", f.tokens[0], shape.vertices.size()));
        }
        shape.vertices.emplace_back(number(f, f.tokens[1]), number(f, f.tokens[2]), number(f, f.tokens[3]));
      } else if (f.key == "face") {
        if (f.tokens.size() != 3) fail(f, "expected three vertex indices");
      } else if (f.key == "mirror") {
        once(seen, f);
        if (f.tokens.size() != 2) fail(f, "expected a shape name and an axis");
        const std::string& axis = f.tokens[1];
        if (axis != "x" && axis != "y" && axis != "z") fail(f, fmt::format("axis '{}' is not x, y or z", axis));
        mirrors_.push_back({chain_.shapes.size(), f.tokens[0], axis[0] - 'x', f});
      } else {
        fail(f, "unknown key in [zeo::shape]");
      }
    }
    if (shape.name.empty()) throw ZtkError(fmt::format("{}:{}: name: missing in [zeo::shape]", file_, s.line));
    chain_.shapes.push_back(std::move(shape));
  }

  void read_link(const Section& s) {
    Link link;
    link.line = s.line;
    std::map<std::string, int> seen;
    for (const Field& f : s.fields) {
      if (f.key != "shape") once(seen, f);
      if (f.key == "name") {
        link.name = single(f);
      } else if (f.key == "jointtype") {
        const std::string& t = single(f);
        if (t == "float") link.joint = JointType::Float;
        else if (t == "revolute") link.joint = JointType::Revolute;
        else if (t == "fixed") link.joint = JointType::Fixed;
        else fail(f, fmt::format("unsupported joint type '{}' (float, revolute, fixed)", t));
      } else if (f.key == "max") {
        link.max_deg = number(f, single(f));
      } else if (f.key == "min") {
        link.min_deg = number(f, single(f));
      } else if (f.key == "mass") {
        link.mass = number(f, single(f));
        if (!(link.mass >= 0.0)) fail(f, fmt::format("mass {} is negative", link.mass));
      } else if (f.key == "inertia") {
        const auto v = numbers_block(f, 9);
        link.inertia = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
        if ((link.inertia - link.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12) fail(f, "not symmetric");
      } else if (f.key == "frame") {
        const auto v = numbers_block(f, 12);
        const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> m(v.data());
        link.rotation = m.leftCols<3>();
        link.translation = m.col(3);
        const double orthogonality = (link.rotation.transpose() * link.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
        if (orthogonality > 1e-6 || link.rotation.determinant() < 0.0) {
          fail(f, fmt::format("the rotation part is not a rotation (|R^T R - I| = {:.3g}, det = {:.6g})",
                              orthogonality, link.rotation.determinant()));
        }
      } else if (f.key == "COM") {
        const auto v = numbers_block(f, 3);
        link.com = {v[0], v[1], v[2]};
      } else if (f.key == "parent") {
        link.parent = single(f);
      } else if (f.key == "shape") {
        link.shapes.push_back(single(f));
      } else {
        fail(f, "unknown key in [roki::link]");
      }
    }
    if (link.name.empty()) throw ZtkError(fmt::format("{}:{}: name: missing in [roki::link]", file_, s.line));
    if (!seen.count("jointtype")) throw ZtkError(fmt::format("{}:{}: jointtype: missing in link '{}'", file_, s.line, link.name));
    chain_.links.push_back(std::move(link));
  }

  void read_init(const Section& s) {
    for (const Field& f : s.fields) {
      if (f.key != "joint") fail(f, "unknown key in [roki::chain::init]");
      if (f.tokens.size() != 7) fail(f, "expected the floating link's name and six numbers (position, angle-axis)");
      chain_.initial.link = f.tokens[0];
      for (int k = 0; k < 3; ++k) {
        chain_.initial.position(k) = number(f, f.tokens[static_cast<std::size_t>(1 + k)]);
        chain_.initial.angle_axis(k) = number(f, f.tokens[static_cast<std::size_t>(4 + k)]);
      }
    }
  }

  void resolve_mirrors() {
    for (const Mirror& m : mirrors_) {
      const Shape* source = chain_.find_shape(m.source);
      if (!source) fail(m.field, fmt::format("no shape named '{}'", m.source));
      if (source->vertices.empty()) fail(m.field, fmt::format("shape '{}' has no vertices of its own", m.source));
      Shape& target = chain_.shapes[m.shape];
      if (!target.vertices.empty()) fail(m.field, "a mirrored shape cannot list vertices too");
      target.vertices = source->vertices;
      for (Eigen::Vector3d& v : target.vertices) v(m.axis) = -v(m.axis);
    }
  }

  void validate() const {
    const Link* root = nullptr;
    for (const Link& l : chain_.links) {
      const auto where = fmt::format("{}:{}: link '{}'", file_, l.line, l.name);
      if (std::count_if(chain_.links.begin(), chain_.links.end(), [&](const Link& o) { return o.name == l.name; }) > 1) {
        throw ZtkError(where + ": name given twice");
      }
      if (l.joint == JointType::Float) {
        if (root) throw ZtkError(where + ": jointtype: a second floating link");
        if (!l.parent.empty()) throw ZtkError(where + ": parent: a floating link has no parent");
        root = &l;
      } else if (l.parent.empty()) {
        throw ZtkError(where + ": parent: missing (only the floating link has none)");
      } else if (!chain_.find_link(l.parent)) {
        throw ZtkError(fmt::format("{}: parent: no link named '{}'", where, l.parent));
      }
      if (l.joint == JointType::Revolute && l.min_deg && l.max_deg && !(*l.min_deg < *l.max_deg)) {
        throw ZtkError(fmt::format("{}: min: {} is not below max {}", where, *l.min_deg, *l.max_deg));
      }
      if (l.joint == JointType::Revolute && !(l.mass > 0.0)) throw ZtkError(where + ": mass: a moving link needs mass");
      for (const std::string& s : l.shapes) {
        if (!chain_.find_shape(s)) throw ZtkError(fmt::format("{}: shape: no shape named '{}'", where, s));
      }
    }
    if (!root) throw ZtkError(fmt::format("{}: no floating (jointtype: float) link", file_));
    if (chain_.initial.link != root->name) {
      throw ZtkError(fmt::format("{}: [roki::chain::init] joint: expected the floating link '{}', got '{}'", file_,
                                 root->name, chain_.initial.link));
    }
  }

  struct Mirror {
    std::size_t shape;
    std::string source;
    int axis;
    Field field;
  };

  std::string file_;
  std::vector<std::string>& warnings_;
  Chain chain_;
  std::vector<Mirror> mirrors_;
};

}  // namespace

Chain parse_chain(std::istream& in, const std::string& file, std::vector<std::string>& warnings) {
  Tokenizer tokenizer(in, file);
  return Interpreter(file, warnings).run(tokenizer.sections());
}

}  // namespace pedilab::ztk
