#include "bondsim/scene/stl_mesh.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "bondsim/scene/scene_error.h"
#include "test_paths.h"

namespace bondsim::scene {
namespace {

std::string errorOf(std::string_view bytes) {
  try {
    parseStl(bytes, "mem.stl");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StlMesh, ReadsAsciiFixture) {
  const Mesh m = readStl(test::dataRoot() / "Parts" / "cube_ascii.stl");
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.triangles[0].vertices[0], (Vec3{-0.5, -0.5, -0.5}));
  EXPECT_EQ(m.triangles[0].normal, (Vec3{0, 0, -1}));
}

TEST(StlMesh, ReadsBinaryWhoseHeaderSaysSolid) {
  const Mesh m = readStl(test::dataRoot() / "Parts" / "sub" / "tetra_binary.stl");
  ASSERT_EQ(m.triangles.size(), 4u);
  EXPECT_NEAR(m.triangles[1].vertices[1].x, 0.1, 1e-7);
}

TEST(StlMesh, BinaryRoundTrip) {
  Mesh m;
  m.triangles.push_back({{0, 0, 1}, {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}});
  m.triangles.push_back({{0, 0, -1}, {Vec3{0, 0, 0}, Vec3{0, 1, 0}, Vec3{0.25, 0.5, 0}}});
  const std::string bytes = binaryStlBytes(m, "header");
  EXPECT_EQ(bytes.size(), 84u + 2 * 50u);
  const Mesh back = parseStl(bytes, "rt");
  ASSERT_EQ(back.triangles.size(), 2u);
  EXPECT_EQ(back.triangles[1].vertices[2], (Vec3{0.25, 0.5, 0}));
  const auto file = std::filesystem::temp_directory_path() / "bondsim_stl_rt.stl";
  writeBinaryStl(m, file, "x");
  EXPECT_EQ(readStl(file).triangles.size(), 2u);
  std::filesystem::remove(file);
}

TEST(StlMesh, FacetNormal) {
  const Vec3 n = facetNormal({0, 0, 0}, {2, 0, 0}, {0, 3, 0});
  EXPECT_EQ(n, (Vec3{0, 0, 1}));
  EXPECT_EQ(facetNormal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), (Vec3{}));
}

TEST(StlMesh, Errors) {
  EXPECT_NE(errorOf("garbage").find("mem.stl: not an STL file"), std::string::npos);
  EXPECT_NE(errorOf("solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 zz\n")
                .find("mem.stl:4: ASCII STL: expected a number, got 'zz'"),
            std::string::npos);
  // STL stores float32: a finite double beyond its range would be written as inf (found by
  // tests/fuzz/stl_reader_fuzz.cpp; tests/fuzz/corpus/stl_reader/malformed_float_overflow.stl)
  EXPECT_NE(errorOf("solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 1e39\n")
                .find("mem.stl:4: ASCII STL: number out of the float range of STL: '1e39'"),
            std::string::npos);
  EXPECT_NE(errorOf("solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n")
                .find("unexpected end of file"),
            std::string::npos);
  EXPECT_NE(errorOf("solid x\n facet normal 0 0 1\n inner loop\n").find("expected 'outer'"),
            std::string::npos);
  // a binary file cut short no longer fits its triangle count
  std::string bytes(84 + 50, '\0');
  const std::uint32_t n = 2;
  std::memcpy(bytes.data() + 80, &n, 4);
  EXPECT_NE(errorOf(bytes).find("does not fit a binary STL"), std::string::npos);
  EXPECT_THROW(readStl("/nonexistent.stl"), SceneError);
}

}  // namespace
}  // namespace bondsim::scene
