// The multiplier fields of a Scene behind their one interface (augmented_field.h): the
// augmented rim of a disk patch, lifted off its place, has the lift as its position error;
// one update moves its multipliers; values and set_values restore them and refuse a field
// of another size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/scene.h"

namespace memshell::scene {
namespace {

TEST(AugmentedField, RimFieldErrorUpdateAndValues) {
  const LoadedCase lc = load_case(
      (std::filesystem::path(MEMSHELL_SOURCE_DIR) / "cases" / "piezo_footprint.toml").string(),
      {"mesh.outer=50.0", "mesh.edge_length=4.0", "mesh.edge_length_outer=10.0",
       "boundary.0.penalty=10.0", "boundary.0.enforcement=\"augmented\"", "output.formats=[]"});
  Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
  ASSERT_TRUE(scene.has_rim_multipliers());
  ASSERT_FALSE(scene.has_local_area());
  RimField& rim = *scene.rim_field();
  ASSERT_EQ(scene.augmented_fields().size(), 1u);
  EXPECT_EQ(scene.augmented_fields()[0], &rim);

  const std::vector<double> zero = rim.values();
  ASSERT_FALSE(zero.empty());
  EXPECT_TRUE(std::all_of(zero.begin(), zero.end(), [](double v) { return v == 0.0; }));

  // Control points lifted by 0.5 nm: the limit surface translates with them (the Loop basis
  // reproduces affine maps), so the rim is 0.5 nm above its place everywhere.
  assembly::State s = scene.initial_state();
  s.x.col(2).array() += 0.5;
  const RimConditionError e = rim.condition_error(s);
  EXPECT_NEAR(e.position, 0.5, 1e-9);
  EXPECT_FALSE(e.met);
  const AugmentedField& field = rim;
  EXPECT_EQ(field.error(s), std::max(e.slope, e.position / scene.edge_length()));
  EXPECT_GE(field.error(s), 0.5 / scene.edge_length());

  rim.update(s);
  const std::vector<double> updated = rim.values();
  ASSERT_EQ(updated.size(), zero.size());
  double largest = 0.0;
  for (double v : updated) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 0.0);

  rim.set_values(zero);
  EXPECT_EQ(rim.values(), zero);
  rim.set_values(updated);
  EXPECT_EQ(rim.values(), updated);
  EXPECT_THROW(rim.set_values(std::vector<double>(zero.size() + 1, 0.0)), Error);
}

}  // namespace
}  // namespace memshell::scene
