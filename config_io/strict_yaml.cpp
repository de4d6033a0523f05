#include "config_io/strict_yaml.hpp"

#include "config_io/text_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mpcb::config_io {

namespace {

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    default: return "an undefined value";
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

/// Records the keys of one level of a description (sections are not entered).
class KeyList final : public Fields {
 public:
  std::vector<std::string> keys;
  void real(const char* key, double&, Rule) override { keys.emplace_back(key); }
  void integer(const char* key, int&, int, int) override { keys.emplace_back(key); }
  void boolean(const char* key, bool&) override { keys.emplace_back(key); }
  void choice(const char* key, int&, std::span<const std::string_view>) override { keys.emplace_back(key); }
  void section(const char* key, const Body&, const char*) override { keys.emplace_back(key); }
  void check(bool, const char*, const std::string&) override {}
};

std::vector<std::string> keys_of(const Fields::Body& body) {
  KeyList k;
  body(k);
  return k.keys;
}

/// Lists the values of a description.
class Lister final : public Fields {
 public:
  Lister(std::vector<Entry>& out, std::string path) : out_(out), path_(std::move(path)) {}
  void real(const char* key, double& v, Rule) override { add(key, v); }
  void integer(const char* key, int& v, int, int) override { add(key, static_cast<long long>(v)); }
  void boolean(const char* key, bool& v) override { add(key, v); }
  void choice(const char* key, int& i, std::span<const std::string_view> names) override {
    add(key, std::string(names[static_cast<std::size_t>(i)]));
  }
  void section(const char* key, const Body& body, const char*) override {
    Lister child(out_, path_ + key + ".");
    body(child);
  }
  void check(bool, const char*, const std::string&) override {}

 private:
  void add(const char* key, Value v) { out_.push_back({path_ + key, std::move(v)}); }
  std::vector<Entry>& out_;
  std::string path_;
};

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (;;) {
    const std::size_t dot = key.find('.', from);
    parts.push_back(key.substr(from, dot - from));
    if (dot == std::string::npos) return parts;
    from = dot + 1;
  }
}

}  // namespace

/// Reads one map of a document at a dotted path.
class Reader final : public Fields {
 public:
  Reader(const Document& doc, YAML::Node node, std::string path)
      : doc_(doc), node_(std::move(node)), path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& key, const std::string& what) const {
    std::ostringstream os;
    os << "[mpcb::config] " << doc_.source_;
    if (const auto it = doc_.overrides_.find(key); it != doc_.overrides_.end()) {
      os << ", --set " << key << "=" << it->second;
    } else if (!mark.is_null()) {
      os << ":" << mark.line + 1 << ":" << mark.column + 1;
    }
    os << ": key '" << key << "': " << what;
    throw std::invalid_argument(os.str());
  }

  /// Fails unless every key of the map is in `allowed`.
  void only(const std::vector<std::string>& allowed, const char* noun) const {
    std::map<std::string, int> first_line;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      // yaml-cpp keeps both entries of a repeated key and reads the first: the other would be
      // ignored without a word.
      if (const auto [at, fresh] = first_line.emplace(k, it->first.Mark().line + 1); !fresh) {
        fail(it->first.Mark(), qualified(k), "duplicate key (first at line " + std::to_string(at->second) + ")");
      }
      if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
      fail(it->first.Mark(), qualified(k),
           std::string("unknown ") + noun + " '" + k + "' in " +
               (path_.empty() ? std::string("the top level") : "'" + path_ + "'") + " (known: " + joined(allowed) +
               ")");
    }
  }

  void real(const char* key, double& value, Rule rule) override {
    const YAML::Node n = get(key);
    double v = 0.0;
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) fail(n.Mark(), qualified(key), "expected a number, got " + kind_of(n));
    if (!std::isfinite(v)) fail(n.Mark(), qualified(key), "must be finite");
    if (rule == Rule::kNonNegative && v < 0.0) fail(n.Mark(), qualified(key), "must be ≥ 0, got " + n.Scalar());
    if (rule == Rule::kPositive && !(v > 0.0)) fail(n.Mark(), qualified(key), "must be > 0, got " + n.Scalar());
    value = v;
  }

  void integer(const char* key, int& value, int lo, int hi) override {
    const YAML::Node n = get(key);
    long long v = 0;
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<long long>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) fail(n.Mark(), qualified(key), "expected an integer, got " + kind_of(n));
    if (v < lo || v > hi) {
      fail(n.Mark(), qualified(key),
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + n.Scalar());
    }
    value = static_cast<int>(v);
  }

  void boolean(const char* key, bool& value) override {
    const YAML::Node n = get(key);
    if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) {
      value = n.Scalar() == "true";
      return;
    }
    fail(n.Mark(), qualified(key), "expected true or false, got " + kind_of(n));
  }

  void choice(const char* key, int& index, std::span<const std::string_view> names) override {
    const YAML::Node n = get(key);
    for (std::size_t i = 0; n.IsScalar() && i < names.size(); ++i) {
      if (n.Scalar() == names[i]) {
        index = static_cast<int>(i);
        return;
      }
    }
    std::vector<std::string> list(names.begin(), names.end());
    fail(n.Mark(), qualified(key), "expected one of " + joined(list) + ", got " + kind_of(n));
  }

  void section(const char* key, const Body& body, const char* noun) override {
    const YAML::Node n = get(key);
    if (!n.IsMap()) fail(n.Mark(), qualified(key), "expected a map, got " + kind_of(n));
    Reader child(doc_, n, qualified(key));
    child.only(keys_of(body), noun);
    body(child);
  }

  void check(bool ok, const char* key, const std::string& what) override {
    if (!ok) fail(get(key).Mark(), qualified(key), what);
  }

 private:
  std::string qualified(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node get(const char* key) const {
    const YAML::Node n = node_[key];
    if (!n.IsDefined()) fail(node_.Mark(), qualified(key), "missing (required)");
    return n;
  }

  const Document& doc_;
  YAML::Node node_;
  std::string path_;
};

std::vector<Entry> entries(const Fields::Body& describe) {
  std::vector<Entry> out;
  Lister l(out, "");
  describe(l);
  return out;
}

std::string to_text(const Value& value) {
  struct Text {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      char buf[64];
      const auto r = std::to_chars(buf, buf + sizeof buf, d);
      return std::string(buf, r.ptr);
    }
    std::string operator()(const std::string& s) const { return s; }
  };
  return std::visit(Text{}, value);
}

std::string canonical_text(const std::vector<Entry>& list) {
  std::vector<const Entry*> sorted;
  for (const Entry& e : list) sorted.push_back(&e);
  std::sort(sorted.begin(), sorted.end(), [](const Entry* a, const Entry* b) { return a->key < b->key; });
  std::string text;
  for (const Entry* e : sorted) text += e->key + "=" + to_text(e->value) + "\n";
  return text;
}

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::string configuration_hash(const std::vector<Entry>& list) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(canonical_text(list))));
  return buf;
}

Document Document::parse(const std::string& text, const std::string& source) {
  Document d;
  d.source_ = source;
  try {
    d.root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Reader(d, YAML::Node(), "").fail(e.mark, "<syntax>", e.msg);
  }
  return d;
}

Document Document::load(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const InputFileError& e) {
    throw std::invalid_argument("[mpcb::config] configuration file '" + path + "': " + e.reason());
  }
  return parse(text, path);
}

Document Document::of(const std::vector<Entry>& values, const std::string& source) {
  Document d;
  d.source_ = source;
  d.root_ = YAML::Node(YAML::NodeType::Map);
  for (const Entry& e : values) d.put(e.key, to_text(e.value));
  return d;
}

void Document::put(const std::string& key, const std::string& value) {
  if (!root_.IsMap()) root_ = YAML::Node(YAML::NodeType::Map);
  const std::vector<std::string> parts = split(key);
  YAML::Node n(root_);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!n[parts[i]].IsMap()) n[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node child = n[parts[i]];
    n.reset(child);
  }
  n[parts.back()] = value;
}

void Document::set(const std::string& key, const std::string& value, const Fields::Body& describe) {
  const std::vector<Entry> known = entries(describe);
  const auto is = [&](const Entry& e) { return e.key == key; };
  if (std::find_if(known.begin(), known.end(), is) == known.end()) {
    // Name the keys known at the deepest section the key reaches.
    std::string at;
    for (const std::string& part : split(key)) {
      const std::string deeper = at.empty() ? part : at + "." + part;
      const bool section = std::any_of(known.begin(), known.end(),
                                       [&](const Entry& e) { return e.key.rfind(deeper + ".", 0) == 0; });
      if (!section) break;
      at = deeper;
    }
    std::vector<std::string> next;
    for (const Entry& e : known) {
      if (!at.empty() && e.key.rfind(at + ".", 0) != 0) continue;
      const std::string rest = at.empty() ? e.key : e.key.substr(at.size() + 1);
      const std::string name = rest.substr(0, rest.find('.'));
      if (std::find(next.begin(), next.end(), name) == next.end()) next.push_back(name);
    }
    const std::string where = at.empty() ? "the top level" : "'" + at + "'";
    const std::string what = at == key ? "' is a section, not a value (its keys: " : "' is unknown (known in " + where + ": ";
    throw std::invalid_argument("[mpcb::config] --set " + key + "=" + value + ": key '" + key + what +
                                joined(next) + ")");
  }
  put(key, value);
  overrides_[key] = value;
}

void Document::assign(const std::string& assignment, const Fields::Body& describe) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("[mpcb::config] --set '" + assignment + "': expected key=value (a dotted key, "
                                "e.g. gap_acceptance.enabled=false)");
  }
  set(assignment.substr(0, eq), assignment.substr(eq + 1), describe);
}

void Document::read(const Fields::Body& describe, bool whole) const {
  const Reader top(*this, root_, "");
  if (!root_.IsMap()) top.fail(root_.Mark(), "<top level>", "expected a map of sections, got " + kind_of(root_));
  Reader r(*this, root_, "");
  if (whole) r.only(keys_of(describe), "section");
  describe(r);
}

}  // namespace mpcb::config_io
