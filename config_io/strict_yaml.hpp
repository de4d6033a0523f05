#pragma once
/// Strict reading of the YAML configuration (config/default.yaml), for every part of the project.
///
/// A part describes its settings once, as calls on a `Fields` (`f.real("zeta", s.zeta,
/// Rule::kPositive)`, `f.section("zones", …)`); the same description reads a document (`Document::
/// read`) and lists the values (`entries`, for the effective configuration of a run and its hash).
///
/// Reading is strict: every described key must be present with the right type and a valid value,
/// and no other key may stand in a described map. Any violation throws std::invalid_argument
///   "[mpcb::config] <file>:<line>:<column>: key '<a.b.c>': <what>"
/// and for a value set on the command line (`Document::set`) "<file>, --set a.b.c=V: key …".

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace mpcb::config_io {

enum class Rule { kAny, kNonNegative, kPositive };

/// The fields of a configuration, visited in the order of the file.
class Fields {
 public:
  using Body = std::function<void(Fields&)>;
  virtual ~Fields() = default;
  /// A finite number; `rule` bounds it below.
  virtual void real(const char* key, double& value, Rule rule = Rule::kAny) = 0;
  /// An integer in [lo, hi].
  virtual void integer(const char* key, int& value, int lo, int hi) = 0;
  /// `true` or `false`.
  virtual void boolean(const char* key, bool& value) = 0;
  /// One of `names`, by its position.
  virtual void choice(const char* key, int& index, std::span<const std::string_view> names) = 0;
  /// A map whose fields `body` describes; `noun` names its keys in messages ("key", "primitive").
  virtual void section(const char* key, const Body& body, const char* noun = "key") = 0;
  /// A condition between values of this section: unless `ok`, reading fails at `key` with `what`.
  virtual void check(bool ok, const char* key, const std::string& what) = 0;
};

/// One value of a configuration at its dotted key.
using Value = std::variant<bool, long long, double, std::string>;
struct Entry {
  std::string key;
  Value value;
  bool operator==(const Entry&) const = default;
};

/// Every value `describe` visits, in its order (a key of a section is "section.key").
std::vector<Entry> entries(const Fields::Body& describe);

/// The canonical text of a value: reals in the shortest form that reads back to the same double
/// (std::to_chars), integers in decimal, booleans true / false, text as it is.
std::string to_text(const Value& value);

/// "key=value\n" per entry, in byte order of the keys: the canonical serialisation hashed.
std::string canonical_text(const std::vector<Entry>& entries);
/// 64-bit FNV-1a.
std::uint64_t fnv1a64(std::string_view bytes);
/// fnv1a64 of canonical_text, as 16 lower-case hex digits.
std::string configuration_hash(const std::vector<Entry>& entries);

/// A YAML document of settings and the values set on the command line.
class Document {
 public:
  /// Throws std::invalid_argument naming `source`, line and column on a syntax error.
  static Document parse(const std::string& text, const std::string& source);
  /// Throws std::invalid_argument naming the file when it cannot be read.
  static Document load(const std::string& path);
  /// The document of these values (the built-in defaults, for instance).
  static Document of(const std::vector<Entry>& values, const std::string& source);

  /// Sets the value at dotted `key` to the scalar `value` (before reading: the value is checked
  /// as any other, and an error names the assignment). The key must be one `describe` visits;
  /// otherwise throws std::invalid_argument naming it and the keys known where it points.
  void set(const std::string& key, const std::string& value, const Fields::Body& describe);
  /// set() of an assignment "key=value".
  void assign(const std::string& assignment, const Fields::Body& describe);

  /// Reads every field `describe` visits. `whole`: the top level may hold no other section
  /// (false: other top-level sections are left to whoever reads them).
  void read(const Fields::Body& describe, bool whole = true) const;

  const std::string& source() const { return source_; }

 private:
  friend class Reader;
  void put(const std::string& key, const std::string& value);

  std::string source_;
  YAML::Node root_;
  std::map<std::string, std::string> overrides_;  // dotted key → value set on the command line
};

}  // namespace mpcb::config_io
