// Texture synthesis on surfaces (Turk 2001): coloured from the exemplar, the same for any thread
// count, and scoring, on flattened neighbourhoods, within a stated factor of the image method.
#include "proctex/synth/surface_synthesis.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "proctex/image/image_io.h"
#include "proctex/surface/direction_field.h"
#include "proctex/surface/surface_test_util.h"
#include "proctex/surface/sweep.h"
#include "proctex/synth/score.h"
#include "proctex/synth/pyramid.h"
#include "proctex/synth/surface_score.h"

namespace proctex::synth {
namespace {

struct SphereCase {
  surface::PointHierarchy hierarchy;
  std::vector<std::vector<Vec3f>> field;
  std::vector<std::vector<float>> sweep;
};

SphereCase sphere_setup(std::size_t vertices) {
  static const surface::SurfaceMesh s = surface::prepare_surface(surface::testing::uv_sphere(32, 64), "sphere");
  SphereCase out;
  surface::HierarchyOptions options;
  options.finest = vertices;
  options.levels = 3;
  out.hierarchy = surface::build_hierarchy(s, options);
  std::vector<Vec3f> guide(out.hierarchy.points.size(), Vec3f{0, 1, 0});  // along y: pole to pole
  out.field = surface::hierarchy_directions(out.hierarchy, {}, guide);
  out.sweep = surface::sweep_distances(out.hierarchy, out.field);
  return out;
}

image::Image exemplar(const char* name) {
  return image::read_image(std::string(PROCTEX_SOURCE_DIR) + "/examples/exemplars/" + name + ".png");
}

TEST(SurfaceSynthesis, ColoursComeFromTheExemplarAndDoNotDependOnThreads) {
  const SphereCase s = sphere_setup(3200);
  const image::Image e = exemplar("granite");
  SurfaceSynthOptions options;
  options.threads = 1;
  const auto one = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, options);
  options.threads = 2;
  const auto two = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, options);
  ASSERT_EQ(one.size(), 3u);
  for (std::size_t l = 0; l < 3; ++l) {
    ASSERT_EQ(one[l].coords.size(), s.hierarchy.counts[l]);
    EXPECT_EQ(one[l].colours, two[l].colours);
  }
  for (std::size_t v = 0; v < one[0].coords.size(); ++v) {
    const Coord c = one[0].coords[v];
    ASSERT_LT(c.x, e.width);
    ASSERT_EQ(one[0].colours[v], e.at(c.x, c.y, 0));
  }
}

// The stated factor: the surface's coherence on flattened neighbourhoods is within 4.5x the image
// method's on pixels, for the same exemplar. Much of the gap is the measure, not the texture: a
// flattened sample is interpolated between irregular points, so even the image method's own
// output, laid on the sphere where it is not stretched, scores about 0.9 (the next test). And
// the colours come in the exemplar's proportions: a histogram distance under 0.2. (Matching
// against the crisp exemplar instead of the softened one scores 20% better coherence here but
// 0.25 and 0.37 on the histogram: a smooth patchwork without the bricks' mortar.)
TEST(SurfaceSynthesis, ScoresWithinAFactorOfTheImageMethodSlow) {
  const SphereCase s = sphere_setup(12800);
  for (const char* name : {"granite", "bricks"}) {
    const image::Image e = exemplar(name);
    const auto levels = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, SurfaceSynthOptions{});
    const SurfaceScore surface = score_on_surface(e, s.hierarchy.levels[0], s.field[0], levels[0].colours);
    SynthOptions image_options;
    image_options.width = image_options.height = 128;
    ScoreOptions scoring;
    const Score image_score = score_synthesis(e, synthesize(e, image_options).image, scoring);
    const double image = image_score.coherence_mean;
    std::printf("%s: surface coherence %.3f (%zu points), image %.3f; histogram distance surface %.3f, image %.3f; "
                "levels %.2f %.2f %.2f s\n",
                name, surface.coherence_mean, surface.samples, image, surface.histogram_distance,
                image_score.histogram_distance, levels[2].seconds, levels[1].seconds, levels[0].seconds);
    EXPECT_GT(surface.samples, 1000u);
    EXPECT_LT(surface.coherence_mean, 4.5 * image) << name;
    EXPECT_LT(surface.histogram_distance, 0.2) << name;
  }
}

// The seed's warning about mapping a flat texture onto a curved object: an image synthesis
// projected along z onto the sphere stretches where the surface turns away from z, and there it
// scores worse than the texture grown on the surface itself.
TEST(SurfaceSynthesis, APlanarProjectionStretchesWhereTheSurfaceMethodDoesNotSlow) {
  const SphereCase s = sphere_setup(12800);
  const image::Image e = exemplar("granite");
  const surface::CellGraph& cells = s.hierarchy.levels[0];
  const auto grown = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, SurfaceSynthOptions{});
  // One exemplar pixel per point spacing, the image's x along the field (+y), its y along
  // normal x field (-x where the sphere faces +z).
  SynthOptions image_options;
  image_options.width = image_options.height = 256;
  image_options.tileable = true;
  const image::Image flat = synthesize(e, image_options).image;
  std::vector<float> projected(cells.size() * static_cast<std::size_t>(e.channels));
  std::vector<char> belt(cells.size()), facing(cells.size());
  for (std::size_t v = 0; v < cells.size(); ++v) {
    const Vec3f p = cells.sites[v].position;
    const int x = edge_index(static_cast<int>(std::lround(p[1] / cells.spacing)), flat.width, Edges::wrap);
    const int y = edge_index(static_cast<int>(std::lround(-p[0] / cells.spacing)), flat.height, Edges::wrap);
    for (int c = 0; c < e.channels; ++c) projected[v * static_cast<std::size_t>(e.channels) + static_cast<std::size_t>(c)] = flat.at(x, y, c);
    const float nz = std::fabs(cells.normals[v][2]);
    belt[v] = nz < 0.35f;    // where the projection stretches 3x and more
    facing[v] = nz > 0.9f;   // where it hardly does
  }
  const double grown_belt = score_on_surface(e, cells, s.field[0], grown[0].colours, &belt).coherence_mean;
  const double projected_belt = score_on_surface(e, cells, s.field[0], projected, &belt).coherence_mean;
  const double grown_facing = score_on_surface(e, cells, s.field[0], grown[0].colours, &facing).coherence_mean;
  const double projected_facing = score_on_surface(e, cells, s.field[0], projected, &facing).coherence_mean;
  std::printf("coherence where the projection stretches: grown %.3f, projected %.3f; where it does not: grown %.3f, "
              "projected %.3f\n",
              grown_belt, projected_belt, grown_facing, projected_facing);
  EXPECT_LT(grown_belt, projected_belt);
  // And the flattening's own cost: the image output scores no better than the grown texture even
  // where it is laid on undistorted.
  EXPECT_LT(grown_facing, projected_facing);
}

}  // namespace
}  // namespace proctex::synth

namespace proctex::synth {
namespace {

// The accelerated search against the exhaustive one, on a small sphere: its flattened coherence
// stays within 15% of the reference's.
TEST(SurfaceSynthesis, TheAcceleratedSearchStaysCloseToExhaustiveSlow) {
  const SphereCase s = sphere_setup(3200);
  const image::Image e = exemplar("granite");
  SurfaceSynthOptions options;
  const auto fast = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, options);
  options.search = Search::exhaustive;
  const auto slow = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, options);
  const double fast_score = score_on_surface(e, s.hierarchy.levels[0], s.field[0], fast[0].colours).coherence_mean;
  const double slow_score = score_on_surface(e, s.hierarchy.levels[0], s.field[0], slow[0].colours).coherence_mean;
  std::printf("accelerated %.3f (%.2f s), exhaustive %.3f (%.2f s)\n", fast_score, fast[0].seconds, slow_score,
              slow[0].seconds);
  EXPECT_LT(fast_score, 1.15 * slow_score);
}

// A second pass per level sees full neighbourhoods (the whole level is coloured by then): it
// changes the texture, keeps every colour an exemplar pixel's, and scores no worse.
TEST(SurfaceSynthesis, ASecondPassWithFullNeighbourhoodsScoresNoWorseSlow) {
  const SphereCase s = sphere_setup(3200);
  const image::Image e = exemplar("granite");
  SurfaceSynthOptions options;
  const auto one = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, options);
  options.passes = 2;
  const auto two = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, options);
  EXPECT_NE(one[0].colours, two[0].colours);
  for (std::size_t v = 0; v < two[0].coords.size(); ++v)
    ASSERT_EQ(two[0].colours[v], e.at(two[0].coords[v].x, two[0].coords[v].y, 0));
  const double one_score = score_on_surface(e, s.hierarchy.levels[0], s.field[0], one[0].colours).coherence_mean;
  const double two_score = score_on_surface(e, s.hierarchy.levels[0], s.field[0], two[0].colours).coherence_mean;
  std::printf("one pass %.3f, two passes %.3f\n", one_score, two_score);
  EXPECT_LT(two_score, 1.02 * one_score);
}

// The field along y has singular points at the sphere's poles; the texture there must not smear:
// its coherence near the poles stays within 1.5x of the rest's.
TEST(SurfaceSynthesis, SingularPointsOfTheFieldDoNotSmearTheTextureSlow) {
  const SphereCase s = sphere_setup(12800);
  const image::Image e = exemplar("granite");
  const auto levels = synthesize_on_surface(e, s.hierarchy, s.field, s.sweep, SurfaceSynthOptions{});
  const surface::CellGraph& cells = s.hierarchy.levels[0];
  std::vector<char> poles(cells.size()), rest(cells.size());
  for (std::size_t v = 0; v < cells.size(); ++v) {
    poles[v] = std::fabs(cells.normals[v][1]) > 0.97f;  // within about 14 degrees of a pole
    rest[v] = !poles[v];
  }
  const SurfaceScore at_poles = score_on_surface(e, cells, s.field[0], levels[0].colours, &poles);
  const SurfaceScore elsewhere = score_on_surface(e, cells, s.field[0], levels[0].colours, &rest);
  std::printf("coherence at the poles %.3f (%zu points), elsewhere %.3f\n", at_poles.coherence_mean, at_poles.samples,
              elsewhere.coherence_mean);
  EXPECT_GT(at_poles.samples, 50u);
  EXPECT_LT(at_poles.coherence_mean, 1.5 * elsewhere.coherence_mean);
}

}  // namespace
}  // namespace proctex::synth
