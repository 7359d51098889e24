// The face counts predicted from generator parameters (what the size guard refuses on)
// against the meshes the generators build.
#include "memshell/mesh/generator_face_count.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/generators.h"

namespace memshell::mesh {
namespace {

TEST(GeneratorFaceCount, ClosedGeneratorsAreExact) {
  for (int level = 0; level <= 4; ++level)
    EXPECT_EQ(icosphere_face_count(level), static_cast<double>(icosphere(1.0, level).face_count()));
  for (int n : {1, 3, 8})
    EXPECT_EQ(cube_sphere_face_count(n), static_cast<double>(cube_sphere(1.0, n).face_count()));
  EXPECT_EQ(torus_face_count(20, 7), static_cast<double>(torus(2.0, 1.0, 20, 7).face_count()));
}

TEST(GeneratorFaceCount, MeshedRegionsFollowTheAreaWithinAFifth) {
  struct Row {
    const char* what;
    double predicted, built;
  };
  for (const Row& r : {Row{"disk", disk_face_count(1.0, 0.05), double(disk(1.0, 0.05).face_count())},
                       Row{"graded disk", disk_face_count(1.0, 0.05, 0.1),
                           double(disk(1.0, 0.05, 0.1).face_count())},
                       Row{"steeply graded disk", disk_face_count(20.0, 0.15, 1.5),
                           double(disk(20.0, 0.15, 1.5).face_count())},
                       Row{"graded annulus", annulus_face_count(0.5, 2.0, 0.04, 0.2),
                           double(annulus(0.5, 2.0, 0.04, 0.2).face_count())},
                       Row{"annulus", annulus_face_count(0.5, 1.0, 0.04),
                           double(annulus(0.5, 1.0, 0.04).face_count())},
                       Row{"tube", tube_face_count(1.0, 4.0, 0.1), double(tube(1.0, 4.0, 0.1).face_count())}}) {
    // Graded meshes too: the count integrates the generator's linear grading (a bound by
    // the finest edge length overestimated the Piezo case's disk tenfold).
    EXPECT_LT(r.built, 1.2 * r.predicted) << r.what;
    EXPECT_GT(r.built, 0.8 * r.predicted) << r.what;
  }
  EXPECT_TRUE(std::isinf(triangulated_face_count(1.0, 0.0)));
}

TEST(GeneratorFaceCount, SpecsPredictTheirMeshAndNameTheSizeOption) {
  for (const std::string text : {"icosphere:R=2,level=3", "torus:R=2,r=1,n=40,m=10", "cube_sphere:n=5",
                                 "random_sphere:n=200", "disk:R=1,h=0.1"}) {
    const GeneratorSpec spec = parse_generator_spec(text);
    std::string key;
    const double predicted = predicted_face_count(spec, &key);
    const double built = static_cast<double>(generate_mesh(spec).face_count());
    EXPECT_NEAR(built / predicted, 1.0, 0.2) << text;
    EXPECT_NE(text.find(key + "="), std::string::npos) << text << ": " << key;
  }
}

}  // namespace
}  // namespace memshell::mesh
