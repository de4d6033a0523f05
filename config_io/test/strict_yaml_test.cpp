// The strict reader on a small description: reading, listing, the document of values, --set, and
// the canonical text and its hash.
#include "config_io/strict_yaml.hpp"

#include <gtest/gtest.h>

#include <array>

namespace mpcb::config_io {
namespace {

struct Small {
  double gain = 0.5;
  int count = 3;
  bool on = true;
  int mode = 1;
  double inner = 1e-8;
};

constexpr std::array<std::string_view, 2> kModes = {"slow", "fast"};

Fields::Body small(Small& s) {
  return [&s](Fields& f) {
    f.real("gain", s.gain, Rule::kPositive);
    f.integer("count", s.count, 0, 9);
    f.section("part", [&](Fields& p) {
      p.boolean("on", s.on);
      p.choice("mode", s.mode, kModes);
      p.real("inner", s.inner, Rule::kNonNegative);
      p.check(s.inner < 1.0, "inner", "must be below 1");
    });
  };
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(StrictYaml, ReadsEveryField) {
  Small s;
  Document::parse("gain: 2\ncount: 7\npart:\n  on: false\n  mode: slow\n  inner: 0.25\n", "a.yaml").read(small(s));
  EXPECT_EQ(s.gain, 2.0);
  EXPECT_EQ(s.count, 7);
  EXPECT_FALSE(s.on);
  EXPECT_EQ(s.mode, 0);
  EXPECT_EQ(s.inner, 0.25);
}

TEST(StrictYaml, ListsAndReadsBackItsValuesExactly) {
  Small s;
  s.gain = 0.1 + 0.2;  // not the double nearest 0.3
  const std::vector<Entry> list = entries(small(s));
  ASSERT_EQ(list.size(), 5u);
  EXPECT_EQ(list[0].key, "gain");
  EXPECT_EQ(list[3], (Entry{"part.mode", std::string("fast")}));
  EXPECT_EQ(to_text(list[0].value), "0.30000000000000004");
  EXPECT_EQ(to_text(list[4].value), "1e-08");
  Small t;
  t.gain = 9.0;
  Document::of(list, "<values>").read(small(t));
  EXPECT_EQ(t.gain, s.gain);
  EXPECT_EQ(entries(small(t)), list);
}

TEST(StrictYaml, ErrorsNameFileLineColumnAndKey) {
  Small s;
  const auto read = [&](const std::string& text) {
    return error_of([&] { Document::parse(text, "a.yaml").read(small(s)); });
  };
  EXPECT_EQ(read("gain: 2\ncount: 7\npart:\n  on: false\n  mode: slow\n  inner: 2\n"),
            "[mpcb::config] a.yaml:6:10: key 'part.inner': must be below 1");
  EXPECT_EQ(read("gain: 2\ncount: 7\npart:\n  on: false\n  mode: medium\n  inner: 0\n"),
            "[mpcb::config] a.yaml:5:9: key 'part.mode': expected one of slow, fast, got 'medium'");
  EXPECT_EQ(read("gain: 2\ncount: 7\npart:\n  on: false\n  inner: 0\n"),
            "[mpcb::config] a.yaml:4:3: key 'part.mode': missing (required)");
  EXPECT_EQ(read("gain: 2\ncount: 7\nparts: 1\npart:\n  on: false\n  mode: slow\n  inner: 0\n"),
            "[mpcb::config] a.yaml:3:1: key 'parts': unknown section 'parts' in the top level (known: gain, count, part)");
  EXPECT_EQ(read("- 1\n"), "[mpcb::config] a.yaml:1:1: key '<top level>': expected a map of sections, got a sequence");
  EXPECT_NE(read("gain: [1\n").find("a.yaml:"), std::string::npos);
}

TEST(StrictYaml, ADuplicateKeyIsAnErrorNotIgnored) {
  Small s;
  const auto read = [&](const std::string& text) {
    return error_of([&] { Document::parse(text, "a.yaml").read(small(s)); });
  };
  EXPECT_EQ(read("gain: 2\ncount: 7\npart:\n  on: false\n  mode: slow\n  mode: fast\n  inner: 0\n"),
            "[mpcb::config] a.yaml:6:3: key 'part.mode': duplicate key (first at line 5)");
  EXPECT_EQ(read("gain: 2\ncount: 7\npart:\n  on: false\n  mode: slow\n  inner: 0\ngain: 3\n"),
            "[mpcb::config] a.yaml:7:1: key 'gain': duplicate key (first at line 1)");
}

TEST(StrictYaml, ADirectoryOrADeviceIsNotAConfigurationFile) {
  EXPECT_EQ(error_of([] { Document::load("/dev/zero"); }),
            "[mpcb::config] configuration file '/dev/zero': is not a regular file");
  EXPECT_NE(error_of([] { Document::load("/"); }).find("configuration file '/': is a directory"), std::string::npos);
  EXPECT_NE(error_of([] { Document::load("/nonexistent.yaml"); }).find("'/nonexistent.yaml': cannot open"),
            std::string::npos);
}

TEST(StrictYaml, SetChecksTheKeyAndNamesTheAssignment) {
  Small s;
  Document d = Document::of(entries(small(s)), "<defaults>");
  d.assign("part.mode=slow", small(s));
  d.read(small(s));
  EXPECT_EQ(s.mode, 0);
  EXPECT_EQ(error_of([&] { d.assign("part.speed=1", small(s)); }),
            "[mpcb::config] --set part.speed=1: key 'part.speed' is unknown (known in 'part': on, mode, inner)");
  EXPECT_EQ(error_of([&] { d.assign("=1", small(s)); }).find("expected key=value") != std::string::npos, true);
  d.assign("count=10", small(s));
  EXPECT_EQ(error_of([&] { d.read(small(s)); }),
            "[mpcb::config] <defaults>, --set count=10: key 'count': must be in [0, 9], got 10");
  // A section missing from the file is created by the assignment; its other keys stay missing.
  Document partial = Document::parse("gain: 1\ncount: 1\n", "p.yaml");
  partial.assign("part.on=true", small(s));
  EXPECT_NE(error_of([&] { partial.read(small(s)); }).find("key 'part.mode': missing (required)"), std::string::npos);
}

TEST(StrictYaml, HashIsFnv1aOfTheSortedCanonicalText) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  const std::vector<Entry> list = {{"b", 1.5}, {"a", true}, {"c", 3ll}, {"d", std::string("x")}};
  EXPECT_EQ(canonical_text(list), "a=true\nb=1.5\nc=3\nd=x\n");
  const std::vector<Entry> reordered = {list[3], list[2], list[1], list[0]};
  EXPECT_EQ(configuration_hash(list), configuration_hash(reordered));
  EXPECT_EQ(configuration_hash(list).size(), 16u);
}

}  // namespace
}  // namespace mpcb::config_io
