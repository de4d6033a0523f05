#include <gtest/gtest.h>

#include "ocp/test/error_of.hpp"
#include "ocp/test/test_primitives.hpp"

namespace mpcb::ocp {
namespace {

using testing::agent;
using testing::coupling;
using testing::speed;
using testing::tracker;
using testing::two_inputs;
using testing::error_of;
using testing::vehicle;

TEST(Primitive, EmptyPrimitiveIsNeutral) {
  const Primitive e;
  const Primitive v = vehicle();
  EXPECT_TRUE(e.empty());
  EXPECT_EQ((v + e).describe(), v.describe());
  EXPECT_EQ((e + v).describe(), v.describe());
  EXPECT_EQ((e + e).members().size(), 0u);
  EXPECT_EQ((v + e).members().front(), v.members().front());
}

TEST(Primitive, CompositionConcatenatesMembersInOrder) {
  const Primitive p = vehicle() + tracker() + agent(3);
  ASSERT_EQ(p.members().size(), 3u);
  EXPECT_EQ(p.members()[0]->name, "vehicle");
  EXPECT_EQ(p.members()[1]->name, "tracker");
  EXPECT_EQ(p.members()[2]->name, "agent(3)");
  EXPECT_EQ(p.describe(), "vehicle ⊕ tracker ⊕ agent(3)");
}

TEST(Primitive, ComposeFoldsLeft) {
  const std::vector<Primitive> set{vehicle(), tracker(), speed(), agent(1)};
  EXPECT_EQ(compose(set).describe(), "vehicle ⊕ tracker ⊕ speed ⊕ agent(1)");
  EXPECT_TRUE(compose(std::span<const Primitive>{}).empty());
}

TEST(Primitive, BlockBroughtTwiceNamesBothPrimitives) {
  const std::string msg = error_of([] { (void)(vehicle("first") + vehicle("second")); });
  EXPECT_NE(msg.find("block 'car'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'first'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'second'"), std::string::npos) << msg;
}

TEST(Primitive, AddingToACompositionIsRefused) {
  Primitive p = vehicle() + tracker();
  const std::string msg = error_of([&] { p.add_parameter("x", 1.0); });
  EXPECT_NE(msg.find("atomic"), std::string::npos) << msg;
}

TEST(Primitive, CompositionKeepsTheDefinitionAsComposed) {
  Primitive s = speed();
  const Primitive composed = vehicle() + s;
  s.add_parameter("later", 1.0);  // copy on write: the composition does not see it
  EXPECT_EQ(composed.members()[1]->parameter_names.size(), 2u);
  EXPECT_EQ(s.members()[0]->parameter_names.size(), 3u);
}

TEST(Primitive, MalformedTermsAreRejectedWithNames) {
  Primitive p("mine");
  auto f = make_function<2, 1>([](const auto* a, const double*, auto* y) { y[0] = a[0] * a[1]; });
  std::string msg = error_of([&] { p.add_stage_cost("c", f, {"car.px"}); });
  EXPECT_NE(msg.find("'c' of primitive 'mine'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2"), std::string::npos) << msg;
  msg = error_of([&] { p.add_stage_cost("c", f, {"car.px", "nodot"}); });
  EXPECT_NE(msg.find("'nodot'"), std::string::npos) << msg;
  msg = error_of([&] { p.add_terminal_cost("t", f, {"car.px", "u.jerk"}); });
  EXPECT_NE(msg.find("reads input 'u.jerk'"), std::string::npos) << msg;
  msg = error_of([&] { p.add_block("u", {"a"}, f, {"x.a", "x.b"}); });
  EXPECT_NE(msg.find("block 'u'"), std::string::npos) << msg;
  msg = error_of([&] { p.add_block("b", {"a", "b", "c"}, f, {"b.a", "b.b"}); });
  EXPECT_NE(msg.find("3 variables but its dynamics give 1"), std::string::npos) << msg;
}

TEST(Problem, UnknownBlockNamesReaderAndComposition) {
  const Primitive p = vehicle() + tracker() + agent(1);
  Primitive reader("reads-agent-9");
  reader.add_stage_cost("gap", make_function<1, 1>([](const auto* a, const double*, auto* y) {
                          y[0] = square(a[0]);
                        }),
                        {"agent/9.x"});
  const std::string msg = error_of([&] { Problem(p + reader, two_inputs(), {}); });
  EXPECT_NE(msg.find("'reads-agent-9'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("block 'agent/9'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("vehicle ⊕ tracker ⊕ agent(1)"), std::string::npos) << msg;
}

TEST(Problem, UnknownVariableNamesBlockOwner) {
  Primitive reader("reads-z");
  reader.add_stage_cost("z", make_function<1, 1>([](const auto* a, const double*, auto* y) {
                          y[0] = a[0];
                        }),
                        {"car.z"});
  const std::string msg = error_of([&] { Problem(vehicle() + reader, two_inputs(), {}); });
  EXPECT_NE(msg.find("brought by 'vehicle'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no variable 'z'"), std::string::npos) << msg;
}

TEST(Problem, UnknownInputIsRejected) {
  const std::string msg =
      error_of([&] { Problem(vehicle(), InputSpace{{"steer_rate", "brake"}}, {}); });
  EXPECT_NE(msg.find("input 'jerk'"), std::string::npos) << msg;
}

TEST(Problem, ExclusiveGroupRuleNamesTheClashingPrimitives) {
  Primitive other_lateral("other-lateral", "lateral");
  std::string msg = error_of([&] { Problem(vehicle() + tracker() + other_lateral, two_inputs(), {}); });
  EXPECT_NE(msg.find("more than one lateral"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'tracker', 'other-lateral'"), std::string::npos) << msg;

  Primitive ego2("ego2", "ego dynamics");
  msg = error_of([&] { Problem(vehicle() + ego2, two_inputs(), {}); });
  EXPECT_NE(msg.find("more than one ego dynamics"), std::string::npos) << msg;

  Primitive long2("long2", "longitudinal");
  msg = error_of([&] { Problem(vehicle() + speed() + long2, two_inputs(), {}); });
  EXPECT_NE(msg.find("more than one longitudinal"), std::string::npos) << msg;

  // Groups are names, nothing more: other names, or none, do not clash.
  EXPECT_NO_THROW(Problem(vehicle() + tracker() + Primitive("lane-marker", "marker"), two_inputs(), {}));
  EXPECT_NO_THROW(Problem(vehicle() + tracker() + Primitive("plain"), two_inputs(), {}));
}

TEST(Problem, MalformedInputSpaceOrHorizon) {
  EXPECT_NE(error_of([] { Problem(vehicle(), InputSpace{}, {}); }).find("input space is empty"),
            std::string::npos);
  EXPECT_NE(error_of([] { Problem(vehicle(), InputSpace{{"a", "a"}}, {}); }).find("twice"),
            std::string::npos);
  EXPECT_NE(error_of([] { Problem(vehicle(), two_inputs(), Horizon{0, 0.01}); }).find("step"),
            std::string::npos);
  EXPECT_NE(error_of([] { Problem(vehicle(), two_inputs(), Horizon{10, -1.0}); }).find("dt"),
            std::string::npos);
}

}  // namespace
}  // namespace mpcb::ocp
