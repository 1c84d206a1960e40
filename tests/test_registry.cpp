#include "harness/registry.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace vdem::verification;

namespace {
class Named final : public Case {
public:
  explicit Named(std::string n) : n_(std::move(n)) {}
  std::string name() const override { return n_; }
  std::string requirement() const override { return "r"; }
  std::string source() const override { return "s"; }
  std::string tolerances() const override { return "t"; }
  std::vector<Point> points(const std::string&) const override { return {}; }
  PointRun prepare(const Point& p, const std::string&) const override {
    return [p] { return PointResult{p, {}, {}, {}}; };
  }

private:
  std::string n_;
};
} // namespace

TEST(Registry, RejectsDuplicateNames) {
  Registry r;
  r.add(std::make_unique<Named>("A"));
  EXPECT_THROW(r.add(std::make_unique<Named>("A")), std::invalid_argument);
  EXPECT_NE(r.find("A"), nullptr);
  EXPECT_EQ(r.find("B"), nullptr);
}

TEST(Registry, PointWithoutChecksDoesNotPass) {
  // A point that checked nothing must not count as a pass.
  EXPECT_FALSE(PointResult{}.passed());
  EXPECT_FALSE(SweepResult{}.passed());
}

TEST(Registry, ProjectRegistryHoldsDem02WithItsEighteenPoints) {
  const Registry r = make_registry(VDEM_DATA_ROOT);
  const Case* dem02 = r.find("DEM02");
  ASSERT_NE(dem02, nullptr);
  for (const char* v : {"default", "mfix"}) {
    const auto pts = dem02->points(v);
    ASSERT_EQ(pts.size(), 18u);
    std::set<std::string> labels;
    for (const Point& p : pts)
      labels.insert(p.label);
    EXPECT_EQ(labels.size(), 18u);
    EXPECT_TRUE(labels.count("kn5e5.en0.9"));
    EXPECT_TRUE(labels.count("kn5e4.en1.0"));
  }
}
