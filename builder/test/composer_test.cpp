#include <gtest/gtest.h>

#include <functional>

#include "builder/composer.hpp"
#include "ocp/test/test_primitives.hpp"

namespace mpcb::builder {
namespace {

using ocp::make_function;
using ocp::square;

/// A type made from a function, with a binding that writes nothing (the Composer never binds).
class TestType final : public PrimitiveType {
 public:
  using Maker = std::function<ocp::Primitive(const PrimitiveRequest&)>;
  TestType(std::string name, Maker maker) : PrimitiveType(std::move(name), Role::kUser), maker_(std::move(maker)) {}
  ocp::Primitive make(const PrimitiveRequest& r) const override { return maker_(r); }
  std::unique_ptr<PrimitiveBinding> bind(const ocp::Problem&, int) const override { return nullptr; }

 private:
  Maker maker_;
};

void add(PrimitivePool& pool, const std::string& name, TestType::Maker maker) {
  pool.add(std::make_shared<TestType>(name, std::move(maker)));
}

/// A pool of the ocp test primitives under builder type names.
PrimitivePool test_pool() {
  PrimitivePool pool;
  add(pool, "VEH", [](const PrimitiveRequest& r) { return ocp::testing::vehicle(r.instance_name()); });
  add(pool, "TRK", [](const PrimitiveRequest& r) { return ocp::testing::tracker(r.instance_name()); });
  add(pool, "AG", [](const PrimitiveRequest& r) {
    const std::string block = "ag/" + std::to_string(r.slot);
    ocp::Primitive p(r.instance_name());
    p.add_block(block, {"x", "y"}, make_function<2, 2>([](const auto* a, const double*, auto* y) {
                  y[0] = 0.0 * a[0];
                  y[1] = 0.0 * a[1];
                }),
                {block + ".x", block + ".y"});
    p.add_inequality("dist", make_function<4, 1>([](const auto* a, const double*, auto* y) {
                       y[0] = 1.0 - square(a[0] - a[2]) - square(a[1] - a[3]);
                     }),
                     {"car.px", "car.py", block + ".x", block + ".y"});
    return p;
  });
  return pool;
}

PrimitiveRequest request(std::string type, int slot = -1, std::string reads = "") {
  PrimitiveRequest r;
  r.type = std::move(type);
  r.slot = slot;
  r.reads_block = std::move(reads);
  return r;
}

PrimitiveSet set_with_agents(int n) {
  PrimitiveSet s;
  s.requests = {request("VEH"), request("TRK")};
  for (int i = 0; i < n; ++i) s.requests.push_back(request("AG", i));
  return s;
}

TEST(Composer, ComposesTheSetAndCachesItBySignature) {
  const PrimitivePool pool = test_pool();
  Composer composer(pool, ocp::testing::two_inputs(), ocp::Horizon{});
  bool built = false;
  ocp::Problem& two = composer.compose(set_with_agents(2), &built);
  EXPECT_TRUE(built);
  EXPECT_EQ(two.nx(), 8 + 2 * 2);
  EXPECT_EQ(two.ng(), 2 + 2);
  EXPECT_EQ(two.primitive().describe(), "VEH ⊕ TRK ⊕ AG(0) ⊕ AG(1)");

  ocp::Problem& again = composer.compose(set_with_agents(2), &built);
  EXPECT_FALSE(built);
  EXPECT_EQ(&again, &two);
  ocp::Problem& three = composer.compose(set_with_agents(3), &built);
  EXPECT_TRUE(built);
  EXPECT_EQ(three.nx(), 14);
  EXPECT_EQ(composer.cache_size(), 2u);
}

TEST(Composer, UnknownPrimitiveNamesTheTypeAndThePool) {
  const PrimitivePool pool = test_pool();
  Composer composer(pool, ocp::testing::two_inputs(), ocp::Horizon{});
  PrimitiveSet s = set_with_agents(0);
  s.requests.push_back(request("Teleport"));
  try {
    composer.compose(s);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown primitive 'Teleport'; the pool has: AG, TRK, VEH"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(composer.cache_size(), 0u);
}

TEST(Composer, IncompatibleSetIsRefused) {
  const PrimitivePool pool = test_pool();
  Composer composer(pool, ocp::testing::two_inputs(), ocp::Horizon{});
  PrimitiveSet s = set_with_agents(1);
  s.requests.push_back(request("TRK", -1, "x"));  // a second lateral primitive
  EXPECT_THROW(composer.compose(s), std::invalid_argument);
  PrimitiveSet no_vehicle;
  no_vehicle.requests = {request("TRK")};  // reads block 'car' which nobody brings
  EXPECT_THROW(composer.compose(no_vehicle), std::invalid_argument);
}

TEST(PrimitivePool, DuplicateRegistrationIsRefused) {
  PrimitivePool pool = test_pool();
  EXPECT_THROW(add(pool, "VEH", [](const PrimitiveRequest&) { return ocp::Primitive{}; }),
               std::invalid_argument);
  EXPECT_THROW(pool.add(nullptr), std::invalid_argument);
  EXPECT_TRUE(pool.contains("AG"));
  EXPECT_FALSE(pool.contains("PV"));
}

TEST(PrimitivePool, FactoryMustNameItsPrimitiveAfterTheRequest) {
  PrimitivePool pool;
  add(pool, "X", [](const PrimitiveRequest&) { return ocp::Primitive("wrong"); });
  EXPECT_THROW((void)pool.make(request("X")), std::logic_error);
}

}  // namespace
}  // namespace mpcb::builder
