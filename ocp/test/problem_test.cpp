#include <gtest/gtest.h>

#include <random>

#include "ocp/test/error_of.hpp"
#include "ocp/test/test_primitives.hpp"

namespace mpcb::ocp {
namespace {

using testing::agent;
using testing::coupling;
using testing::error_of;
using testing::speed;
using testing::tracker;
using testing::two_inputs;
using testing::vehicle;

std::vector<double> random_point(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  std::vector<double> z(static_cast<std::size_t>(n));
  for (double& v : z) v = d(rng);
  return z;
}

/// Values of z (in `from`'s layout) moved into `to`'s layout by variable name.
std::vector<double> restrict_to(const Problem& from, const Problem& to, const std::vector<double>& z) {
  std::vector<double> out(static_cast<std::size_t>(to.nz()));
  for (const BlockLayout& b : to.blocks()) {
    for (const std::string& v : b.variables) {
      const std::string name = b.name + "." + v;
      out[static_cast<std::size_t>(to.index_of(name))] = z[static_cast<std::size_t>(from.index_of(name))];
    }
  }
  for (const std::string& u : to.inputs().names) {
    const std::string name = std::string(kInputBlock) + "." + u;
    out[static_cast<std::size_t>(to.index_of(name))] = z[static_cast<std::size_t>(from.index_of(name))];
  }
  return out;
}

TEST(Problem, DimensionsAreTheSumsOfTheParts) {
  for (int agents : {0, 1, 5, 14}) {
    Primitive p = vehicle() + tracker() + speed() + coupling();
    for (int i = 0; i < agents; ++i) p = p + agent(i);
    const Problem prob(p, two_inputs(), {});
    EXPECT_EQ(prob.nx(), 8 + 4 * agents);
    EXPECT_EQ(prob.nu(), 2);
    EXPECT_EQ(prob.ng(), 2 + 1 + agents);  // road (2) + accel (1) + one distance per agent
    EXPECT_EQ(prob.nh(), 1);
    EXPECT_EQ(static_cast<int>(prob.blocks().size()), 1 + agents);
    EXPECT_EQ(static_cast<int>(prob.inequality_labels().size()), prob.ng());
  }
}

TEST(Problem, StateSpaceIsTheOrderedProductOfBlocks) {
  const Problem prob(vehicle() + agent(4) + tracker() + agent(2), two_inputs(), {});
  ASSERT_EQ(prob.blocks().size(), 3u);
  EXPECT_EQ(prob.blocks()[0].name, "car");
  EXPECT_EQ(prob.blocks()[1].name, "agent/4");
  EXPECT_EQ(prob.blocks()[2].name, "agent/2");
  EXPECT_EQ(prob.blocks()[1].offset, 8);
  EXPECT_EQ(prob.blocks()[2].offset, 12);
  EXPECT_EQ(prob.index_of("agent/2.vy"), 15);
  EXPECT_EQ(prob.index_of("u.jerk"), 17);
  EXPECT_THROW((void)prob.index_of("agent/3.x"), std::invalid_argument);
}

TEST(Problem, ControlledBlocksAreThoseTheInputsReach) {
  const Problem prob(vehicle() + agent(1) + agent(2), two_inputs(), {});
  EXPECT_TRUE(prob.blocks()[0].controlled);
  EXPECT_FALSE(prob.blocks()[1].controlled);
  EXPECT_FALSE(prob.blocks()[2].controlled);

  // A block whose dynamics read a controlled block is controlled too (a towed trailer).
  Primitive trailer("trailer");
  trailer.add_block("trailer", {"x"}, make_function<2, 1>([](const auto* a, const double*, auto* y) {
                      y[0] = a[0] - a[1];
                    }),
                    {"car.px", "trailer.x"});
  const Problem towed(vehicle() + trailer, two_inputs(), {});
  EXPECT_TRUE(towed.blocks()[1].controlled);
}

/// A block's dynamics in parts is the same model as in one function: f, ∂f/∂z and which blocks
/// are controlled (here only the second part reads an input).
TEST(Problem, DynamicsInPartsEqualOneFunction) {
  const auto whole = make_function<4, 3>([](const auto* a, const double*, auto* y) {
    y[0] = a[1] * cos(a[0]);
    y[1] = a[1] * sin(a[0]);
    y[2] = a[2] * a[1] + a[3];
  });
  Primitive one("one");
  one.add_block("cart", {"th", "v", "s"}, whole, {"cart.th", "cart.v", "cart.s", "u.jerk"});
  Primitive parts("parts");
  parts.add_block("cart", {"th", "v", "s"},
                  {{make_function<2, 1>([](const auto* a, const double*, auto* y) { y[0] = a[1] * cos(a[0]); }),
                    {"cart.th", "cart.v"}},
                   {make_function<4, 2>([](const auto* a, const double*, auto* y) {
                      y[0] = a[1] * sin(a[0]);
                      y[1] = a[2] * a[1] + a[3];
                    }),
                    {"cart.th", "cart.v", "cart.s", "u.jerk"}}});
  const Problem p1(one, two_inputs(), {}), p2(parts, two_inputs(), {});
  ASSERT_EQ(p1.nz(), p2.nz());
  EXPECT_TRUE(p2.blocks()[0].controlled);
  std::mt19937 rng(3);
  const std::vector<double> z = random_point(p1.nz(), rng);
  std::vector<double> f1(3), f2(3), j1(static_cast<std::size_t>(3 * p1.nz())), j2 = j1;
  p1.dynamics(z.data(), f1.data());
  p2.dynamics(z.data(), f2.data());
  p1.dynamics_jacobian(z.data(), j1.data());
  p2.dynamics_jacobian(z.data(), j2.data());
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(f1[static_cast<std::size_t>(i)], f2[static_cast<std::size_t>(i)]) << i;
  for (std::size_t i = 0; i < j1.size(); ++i) EXPECT_DOUBLE_EQ(j1[i], j2[i]) << i;
  EXPECT_NE(j2[static_cast<std::size_t>(2 * p2.nz() + p2.index_of("u.jerk"))], 0.0);

  Primitive short_parts("short");
  const std::string msg = error_of([&] {
    short_parts.add_block("cart", {"th", "v", "s"},
                          {{make_function<1, 1>([](const auto* a, const double*, auto* y) { y[0] = a[0]; }),
                            {"cart.v"}}});
  });
  EXPECT_NE(msg.find("3 variables but its dynamics give 1"), std::string::npos) << msg;
  EXPECT_NE(error_of([&] { short_parts.add_block("cart", {"th"}, std::vector<DynamicsPart>{}); }).find("no dynamics"),
            std::string::npos);
}

TEST(Problem, CostOfACompositionIsTheSumOfItsParts) {
  std::mt19937 rng(7);
  const Primitive parts[] = {tracker(), speed(), agent(1), agent(2)};
  Primitive all = vehicle();
  for (const Primitive& p : parts) all = all + p;
  const Problem whole(all, two_inputs(), {});
  const Problem alone(vehicle(), two_inputs(), {});
  for (int trial = 0; trial < 20; ++trial) {
    const auto z = random_point(whole.nz(), rng);
    EXPECT_EQ(alone.stage_cost(restrict_to(whole, alone, z).data()), 0.0);
    double sum = 0.0, terminal_sum = 0.0;
    for (const Primitive& p : parts) {
      // Each part needs the blocks it reads; agents also bring their own.
      const Problem part(vehicle() + p, two_inputs(), {});
      const auto zp = restrict_to(whole, part, z);
      sum += part.stage_cost(zp.data());
      terminal_sum += part.terminal_cost(zp.data());
    }
    EXPECT_NEAR(whole.stage_cost(z.data()), sum, 1e-12 * (1.0 + std::abs(sum)));
    EXPECT_NEAR(whole.terminal_cost(z.data()), terminal_sum, 1e-12 * (1.0 + std::abs(terminal_sum)));
    std::vector<double> per_member(whole.members().size());
    whole.stage_cost_by_member(z.data(), per_member.data());
    double member_sum = 0.0;
    for (double c : per_member) member_sum += c;
    EXPECT_NEAR(member_sum, sum, 1e-12 * (1.0 + std::abs(sum)));
    EXPECT_EQ(per_member[0], 0.0);  // the vehicle brings no cost
  }
}

/// Every evaluation of two problems agrees at random points.
void expect_same_problem(const Problem& a, const Problem& b, std::mt19937& rng) {
  ASSERT_EQ(a.nx(), b.nx());
  ASSERT_EQ(a.ng(), b.ng());
  ASSERT_EQ(a.nh(), b.nh());
  ASSERT_EQ(a.primitive().describe(), b.primitive().describe());
  for (int trial = 0; trial < 10; ++trial) {
    const auto z = random_point(a.nz(), rng);
    std::vector<double> fa(static_cast<std::size_t>(a.nx())), fb(fa.size());
    a.dynamics(z.data(), fa.data());
    b.dynamics(z.data(), fb.data());
    EXPECT_EQ(fa, fb);
    EXPECT_EQ(a.stage_cost(z.data()), b.stage_cost(z.data()));
    EXPECT_EQ(a.terminal_cost(z.data()), b.terminal_cost(z.data()));
    std::vector<double> ga(static_cast<std::size_t>(a.ng())), gb(ga.size());
    a.inequalities(z.data(), ga.data());
    b.inequalities(z.data(), gb.data());
    EXPECT_EQ(ga, gb);
    std::vector<double> ha(static_cast<std::size_t>(a.nh())), hb(ha.size());
    a.equalities(z.data(), ha.data());
    b.equalities(z.data(), hb.data());
    EXPECT_EQ(ha, hb);
  }
}

TEST(Problem, CompositionIsAssociative) {
  std::mt19937 rng(11);
  const Primitive p1 = vehicle() + tracker(), p2 = speed() + agent(1), p3 = agent(2) + coupling();
  const Problem left((p1 + p2) + p3, two_inputs(), {});
  const Problem right(p1 + (p2 + p3), two_inputs(), {});
  expect_same_problem(left, right, rng);
}

TEST(Problem, EmptyPrimitiveLeavesTheProblemUnchanged) {
  std::mt19937 rng(13);
  const Primitive p = vehicle() + tracker() + agent(3);
  const Problem plain(p, two_inputs(), {});
  const Problem with_empty(Primitive{} + p + Primitive{}, two_inputs(), {});
  expect_same_problem(plain, with_empty, rng);
}

TEST(Problem, ParametersChangeWithoutRecomposing) {
  Problem prob(vehicle() + speed(), two_inputs(), {});
  std::vector<double> z(static_cast<std::size_t>(prob.nz()), 0.0);
  z[static_cast<std::size_t>(prob.index_of("car.v"))] = 10.0;
  EXPECT_DOUBLE_EQ(prob.stage_cost(z.data()), 0.0);  // v = v_ref = 10
  prob.set_parameter(prob.parameter_index("speed.v_ref"), 12.0);
  EXPECT_DOUBLE_EQ(prob.stage_cost(z.data()), 4.0);
  EXPECT_THROW((void)prob.parameter_index("speed.nothing"), std::invalid_argument);
}

TEST(Problem, MemberLayoutLocatesEachPrimitivesRows) {
  const Problem prob(vehicle() + tracker() + agent(5) + coupling(), two_inputs(), {});
  const auto m = prob.members();
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[1].inequality_offset, 0);
  EXPECT_EQ(m[1].num_inequalities, 2);
  EXPECT_EQ(m[2].inequality_offset, 2);
  EXPECT_EQ(m[2].num_inequalities, 1);
  EXPECT_EQ(m[3].equality_offset, 0);
  EXPECT_EQ(m[3].num_equalities, 1);
  EXPECT_EQ(prob.inequality_labels()[2], "agent(5)/distance[0]");
}

}  // namespace
}  // namespace mpcb::ocp
