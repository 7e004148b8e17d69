// the URDF import: the mapping onto scene elements, saving, round trips and malformed input
#include "bondsim/scene/urdf_import.h"

#include <cmath>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_loader.h"
#include "bondsim/scene/stl_mesh.h"
#include "bondsim/scene/values.h"
#include "bondsim/scene/xml_reader.h"
#include "bondsim/scene/xml_writer.h"
#include "test_files.h"
#include "test_paths.h"

namespace bondsim::scene {
namespace {

namespace fs = std::filesystem;

fs::path urdfDir() {
  return test::dataRoot() / "urdf";
}

// a fresh model root of this test's own
struct TempRoot : testing::ScratchRoot {
  TempRoot()
      : ScratchRoot(std::string("bondsim_urdf_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name()) {}
};

// the first element of `tag` with attribute name = `name` in the subtree of `e`
const Element* find(const Element& e, const std::string& tag, const std::string& name) {
  if (e.name == tag && e.attributeOr("name", "") == name) return &e;
  for (const auto& c : e.children) {
    if (const Element* found = find(*c, tag, name)) return found;
  }
  return nullptr;
}

// the children of `e`, "tag" per element, e.g. "link cuboid render probe"
std::string childTags(const Element& e) {
  std::string out;
  for (const auto& c : e.children) out += (out.empty() ? "" : " ") + c->name;
  return out;
}

double number(const Element& e, const char* attribute) {
  return parseNumber(e.attributeOr(attribute, "")).value_or(NAN);
}

UrdfImport importMapping() {
  UrdfImportOptions options;
  options.packagePaths = {urdfDir() / "packages"};
  options.modelName = "Mapping";
  options.modelId = 4242;
  return importUrdf(urdfDir() / "mapping.urdf", options);
}

TEST(UrdfImport, RootLinkVisualsAndProbeSitAtTheTop) {
  const UrdfImport imported = importMapping();
  const Element& robot = *imported.document.root;
  EXPECT_EQ(robot.name, "robot");
  EXPECT_EQ(robot.attributeOr("id", ""), "4242");
  EXPECT_EQ(robot.attributeOr("name", ""), "Mapping");
  // box -> cuboid, material colour -> render, the link's probe, then the joints in file order
  EXPECT_EQ(childTags(robot), "cuboid render probe joint joint");
  EXPECT_EQ(robot.children[0]->attributeOr("size", ""), "0.4 0.3 0.1");
  EXPECT_EQ(robot.children[1]->attributeOr("ref", ""), robot.children[0]->attributeOr("id", ""));
  EXPECT_EQ(robot.children[1]->attributeOr("color", ""), "0.6 0.65 0.7");
  EXPECT_FALSE(robot.children[1]->hasAttribute("opacity"));
  EXPECT_EQ(robot.children[2]->attributeOr("name", ""), "base");
  EXPECT_EQ(robot.children[2]->attributeOr("position", "absent"), "absent");
  EXPECT_EQ(robot.children[3]->attributeOr("name", ""), "turn");
  EXPECT_EQ(robot.children[4]->attributeOr("name", ""), "mount");
  EXPECT_EQ(imported.links, 5);
  EXPECT_EQ(imported.movingJoints, 3);
  EXPECT_EQ(imported.fixedJoints, 1);
}

TEST(UrdfImport, RevoluteJointKeepsOriginAxisLimitsAndDynamics) {
  const UrdfImport imported = importMapping();
  const Element* turn = find(*imported.document.root, "joint", "turn");
  ASSERT_NE(turn, nullptr);
  EXPECT_EQ(number(*turn, "lower"), -2.5);
  EXPECT_EQ(number(*turn, "upper"), 2.5);
  EXPECT_EQ(number(*turn, "effort"), 30);
  EXPECT_EQ(number(*turn, "velocity"), 1.5);
  EXPECT_EQ(number(*turn, "damping"), 0.2);
  EXPECT_EQ(number(*turn, "friction"), 0.05);
  const Element& link = *turn->children.at(0);
  ASSERT_EQ(childTags(link), "pre drive");
  const Element& pre = *link.children[0];
  ASSERT_EQ(childTags(pre), "translate rotate");
  EXPECT_EQ(pre.children[0]->attributeOr("xyz", ""), "0.1 0 0.05");
  // rpy (0, 0, pi/2): one rotation of 90 degrees about z
  EXPECT_EQ(pre.children[1]->attributeOr("axis", ""), "0 0 1");
  EXPECT_NEAR(number(*pre.children[1], "angle"), 90.0, 1e-12);
  EXPECT_EQ(link.children[1]->attributeOr("type", ""), "rotation");
  EXPECT_EQ(link.children[1]->attributeOr("axis", ""), "0 0 1");
}

TEST(UrdfImport, VisualOriginsBecomeAssembliesAndMaterialsRenders) {
  const UrdfImport imported = importMapping();
  const Element* turn = find(*imported.document.root, "joint", "turn");
  ASSERT_NE(turn, nullptr);
  // column: cylinder + assembly (origin) + render, sphere + assembly + render, probe, lift
  EXPECT_EQ(childTags(*turn), "link cylinder assembly render sphere assembly render probe joint");
  const Element& cylinder = *turn->children[1];
  EXPECT_EQ(number(cylinder, "radius"), 0.04);
  EXPECT_EQ(number(cylinder, "height"), 0.4);
  const Element& place = *turn->children[2];
  EXPECT_EQ(place.attributeOr("ref", ""), cylinder.attributeOr("id", ""));
  EXPECT_EQ(place.children.at(0)->attributeOr("xyz", ""), "0 0 0.2");
  const Element& render = *turn->children[3];
  EXPECT_EQ(render.attributeOr("ref", ""), place.attributeOr("id", ""));
  EXPECT_EQ(render.attributeOr("color", ""), "1 0.5 0");
  EXPECT_EQ(render.attributeOr("opacity", ""), "0.5");
  EXPECT_EQ(turn->children[1]->attributeOr("name", ""), "column_1");
  EXPECT_EQ(turn->children[4]->attributeOr("name", ""), "column_knob");
  EXPECT_EQ(number(*turn->children[4], "radius"), 0.05);
  // rpy (0.1, 0.2, 0.3): translate, then z, y, x rotations in degrees
  const Element& knobPlace = *turn->children[5];
  ASSERT_EQ(childTags(knobPlace), "translate rotate rotate rotate");
  const double toDeg = 180.0 / M_PI;
  EXPECT_NEAR(number(*knobPlace.children[1], "angle"), 0.3 * toDeg, 1e-12);
  EXPECT_NEAR(number(*knobPlace.children[2], "angle"), 0.2 * toDeg, 1e-12);
  EXPECT_NEAR(number(*knobPlace.children[3], "angle"), 0.1 * toDeg, 1e-12);
  // a material-less visual keeps the default colour
  EXPECT_FALSE(turn->children[6]->hasAttribute("color"));
}

TEST(UrdfImport, PrismaticContinuousAndFixedJoints) {
  const UrdfImport imported = importMapping();
  const Element* lift = find(*imported.document.root, "joint", "lift");
  ASSERT_NE(lift, nullptr);
  EXPECT_EQ(lift->children.at(0)->children.at(1)->attributeOr("type", ""), "translation");
  EXPECT_EQ(number(*lift, "upper"), 0.3);
  // continuous: no position limits, and no <limit> in this file at all
  const Element* spin = find(*imported.document.root, "joint", "spin");
  ASSERT_NE(spin, nullptr);
  EXPECT_FALSE(spin->hasAttribute("lower"));
  EXPECT_FALSE(spin->hasAttribute("effort"));
  EXPECT_EQ(spin->children.at(0)->children.at(1)->attributeOr("type", ""), "rotation");
  // fixed: a pre transform and no drive
  const Element* mount = find(*imported.document.root, "joint", "mount");
  ASSERT_NE(mount, nullptr);
  EXPECT_EQ(childTags(*mount), "link probe");
  EXPECT_EQ(childTags(*mount->children[0]), "pre");
}

TEST(UrdfImport, MeshesAreCopiedOnceAndNonUniformScalesBaked) {
  const UrdfImport imported = importMapping();
  ASSERT_EQ(imported.meshes.size(), 3u);
  EXPECT_EQ(imported.meshes[0].part, "Mapping/wedge.stl");
  EXPECT_EQ(imported.meshes[0].bytes, testing::readText(urdfDir() / "meshes" / "wedge.stl"));
  EXPECT_EQ(imported.meshes[1].part, "Mapping/wedge_2.stl");
  EXPECT_EQ(imported.meshes[2].part, "Mapping/fin.stl");
  EXPECT_EQ(imported.meshes[2].source,
            urdfDir() / "packages" / "test_description" / "meshes" / "fin.stl");
  // uniform scale -> the part's scale; "0.1 0.2 0.1" -> a scaled copy with scale 1
  const Element* lift = find(*imported.document.root, "joint", "lift");
  ASSERT_NE(lift, nullptr);
  EXPECT_EQ(childTags(*lift), "link part render part assembly render probe joint");
  EXPECT_EQ(lift->children[1]->attributeOr("file", ""), "Mapping/wedge.stl");
  EXPECT_EQ(number(*lift->children[1], "scale"), 0.1);
  EXPECT_EQ(lift->children[3]->attributeOr("file", ""), "Mapping/wedge_2.stl");
  EXPECT_FALSE(lift->children[3]->hasAttribute("scale"));
  const Mesh scaled = parseStl(imported.meshes[1].bytes, "scaled");
  ASSERT_EQ(scaled.triangles.size(), 4u);
  // the second corner of the first facet is (0, 1, 0) in the file
  EXPECT_NEAR(scaled.triangles[0].vertices[1].y, 0.2, 1e-7);
  EXPECT_NEAR(scaled.triangles[0].vertices[1].x, 0.0, 1e-7);
}

TEST(UrdfImport, PackageUrisResolveInAPackageFolderItselfAndAroundTheUrdf) {
  // a search path entry that is the package folder itself (with a trailing '/')
  UrdfImportOptions options;
  options.packagePaths = {(urdfDir() / "packages" / "test_description").string() + "/"};
  EXPECT_EQ(
      importUrdf(urdfDir() / "mapping.urdf", options).meshes.at(2).source.lexically_normal(),
      (urdfDir() / "packages" / "test_description" / "meshes" / "fin.stl").lexically_normal());
  // no search path: the ROS layout PKG/urdf/robot.urdf finds PKG among the URDF's folders
  TempRoot root;
  const fs::path package = root.path / "test_description";
  fs::create_directories(package / "urdf");
  fs::create_directories(package / "meshes");
  fs::copy_file(urdfDir() / "meshes" / "wedge.stl", package / "meshes" / "fin.stl");
  std::ofstream(package / "urdf" / "one.urdf")
      << "<robot name=\"one\"><link name=\"base\"><visual><geometry>"
         "<mesh filename=\"package://test_description/meshes/fin.stl\"/>"
         "</geometry></visual></link></robot>\n";
  const UrdfImport imported = importUrdf(package / "urdf" / "one.urdf");
  ASSERT_EQ(imported.meshes.size(), 1u);
  EXPECT_EQ(imported.meshes[0].source, package / "meshes" / "fin.stl");
  EXPECT_EQ(imported.meshes[0].part, "one/fin.stl");
}

TEST(UrdfImport, SavedRobotLoadsRoundTripsAndMovesAsTheUrdfSays) {
  TempRoot root;
  const fs::path file = root.path / "Robots" / "Mapping.xml";
  saveUrdfImport(importMapping(), file);
  EXPECT_TRUE(fs::is_regular_file(root.path / "Parts" / "Mapping" / "wedge.stl"));
  EXPECT_TRUE(fs::is_regular_file(root.path / "Parts" / "Mapping" / "wedge_2.stl"));
  EXPECT_TRUE(fs::is_regular_file(root.path / "Parts" / "Mapping" / "fin.stl"));
  // byte-identical after reading and writing again
  const std::string bytes = testing::readText(file);
  EXPECT_EQ(writeString(*readFile(file).root), bytes);
  EXPECT_EQ(bytes.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<robot id=\"4242\"", 0), 0u);

  const SceneInstance scene = loadScene(file);
  EXPECT_EQ(scene.probes.size(), 5u);
  EXPECT_EQ(scene.jointPaths(), (std::vector<std::string>{"Mapping/turn", "Mapping/lift",
                                                          "Mapping/spin", "Mapping/mount"}));
  Kinematics kin(scene);
  auto near = [](const Vec3& a, const Vec3& b) {
    EXPECT_NEAR(a.x, b.x, 1e-12);
    EXPECT_NEAR(a.y, b.y, 1e-12);
    EXPECT_NEAR(a.z, b.z, 1e-12);
  };
  near(kin.probeWorld("Mapping/column"), {0.1, 0, 0.05});
  near(kin.probeWorld("Mapping/sensor"), {-0.15, 0, 0.05});
  // lift 0.2 along the column's z; the wheel sits 0.05 along the carriage's x = the column's x,
  // which turn (pi/2 about z, plus 0.7) points along (-sin 0.7, cos 0.7, 0)
  kin.setJointValue("Mapping/turn", 0.7);
  kin.setJointValue("Mapping/lift", 0.2);
  kin.update();
  near(kin.probeWorld("Mapping/carriage"), {0.1, 0, 0.35});
  near(kin.probeWorld("Mapping/wheel"), {0.1 - 0.05 * std::sin(0.7), 0.05 * std::cos(0.7), 0.35});
}

TEST(UrdfImport, ArmWithRpyOriginsRoundTripsByteForByte) {
  const UrdfImport imported = importUrdf(urdfDir() / "arm6.urdf");
  const std::string bytes = writeString(*imported.document.root);
  EXPECT_EQ(writeString(*readString(bytes, "arm6.xml").root), bytes);
  EXPECT_EQ(imported.document.root->attributeOr("name", ""), "arm6");
  EXPECT_EQ(imported.movingJoints, 7);
  EXPECT_EQ(imported.fixedJoints, 2);
}

TEST(UrdfImport, TheArm3RobotFileIsItsUrdfImported) {
  // models/arm3/Robots/Arm3.xml is what --import-urdf makes of models/arm3/urdf/arm3.urdf
  const fs::path root = fs::path(BONDSIM_SOURCE_DIR) / "models" / "arm3";
  const Document committed = readFile(root / "Robots" / "Arm3.xml");
  UrdfImportOptions options;
  options.modelName = "Arm3";
  options.modelId = parseInteger(committed.root->attributeOr("id", "")).value_or(0);
  const UrdfImport imported = importUrdf(root / "urdf" / "arm3.urdf", options);
  EXPECT_EQ(writeString(*imported.document.root), testing::readText(root / "Robots" / "Arm3.xml"));
  EXPECT_TRUE(imported.meshes.empty());
}

TEST(UrdfImport, SameInputAndIdGiveTheSameBytes) {
  EXPECT_EQ(writeString(*importMapping().document.root),
            writeString(*importMapping().document.root));
}

TEST(UrdfImport, SaveRefusesAFileNameOtherThanTheRobotsName) {
  TempRoot root;
  try {
    saveUrdfImport(importMapping(), root.path / "Robots" / "Other.xml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("must be saved as Mapping.xml"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(root.path / "Parts"));
}

TEST(UrdfImport, SaveIntoAMissingFolderWritesNothing) {
  TempRoot root;
  EXPECT_THROW(saveUrdfImport(importMapping(), root.path / "NoFolder" / "Mapping.xml"), SceneError);
  EXPECT_FALSE(fs::exists(root.path / "Parts" / "Mapping" / "wedge.stl"));
  EXPECT_FALSE(fs::exists(root.path / "NoFolder"));
}

// one malformed fixture: its line and two pieces of the message
struct Malformed {
  const char* file;
  int line;
  const char* element;
  const char* message;
};

const Malformed kMalformed[] = {
    {"malformed_xml.urdf", 5, "XML syntax error", "near '</link>'"},
    {"malformed_not_robot.urdf", 2, "<model>", "must be <robot>"},
    {"malformed_loop.urdf", 10, "<link name=\"a\">",
     "not connected to the root link 'base': a loop in the joint graph (child -> parent: a -> b "
     "-> a)"},
    {"malformed_two_parents.urdf", 14, "<joint name=\"b_to_a\">",
     "link 'a' already has the parent joint 'base_to_a'"},
    {"malformed_missing_parent.urdf", 5, "<joint name=\"shoulder\">",
     "parent link [torso] of joint [shoulder] not found"},
    {"malformed_missing_mesh.urdf", 3,
     "<link name=\"base\">: <mesh filename=\"meshes/nonexistent.stl\">", "mesh file not found: "},
    {"malformed_nan.urdf", 5, "<joint name=\"elbow\">", "Unable to parse component [nan]"},
    {"malformed_inf_limit.urdf", 5, "<joint name=\"elbow\">", "upper value (inf) is not a valid"},
    {"malformed_inf_box.urdf", 3, "<link name=\"base\">", "Unable to parse component [inf]"},
    {"malformed_joint_type.urdf", 5, "<joint name=\"hinge1\">", "has no known type [hinge]"},
    {"malformed_floating.urdf", 5, "<joint name=\"free\">",
     "joint type 'floating' is not supported"},
    {"malformed_dae_mesh.urdf", 3, "<mesh filename=\"meshes/base.dae\">",
     "only STL meshes can be imported, not '.dae' files"},
    {"malformed_unknown_package.urdf", 3, "<link name=\"base\">",
     "cannot resolve 'package://no_such_package/meshes/base.stl': package 'no_such_package' was "
     "not found"},
    {"malformed_bad_stl.urdf", 3, "<mesh filename=\"meshes/broken.stl\">",
     "not a readable STL file: "},
    {"malformed_two_roots.urdf", 3, "<link name=\"left\">",
     "Two root links found: [left] and [right]"},
    {"malformed_zero_axis.urdf", 5, "<joint name=\"elbow\">",
     "<axis xyz=\"0 0 0\"> has no direction"},
    {"malformed_name.urdf", 4, "<link name=\"upper arm\">", "the name cannot be a scene name"},
    {"malformed_name_clash.urdf", 4, "<link name=\"wrist\">",
     "the name is also used by <joint name=\"wrist\"> at line 5"},
};

TEST(UrdfImport, EveryMalformedFixtureIsRefusedNamingFileLineAndElement) {
  int count = 0;
  for (const fs::path& entry : fs::directory_iterator(urdfDir())) {
    if (entry.filename().string().rfind("malformed_", 0) == 0) ++count;
  }
  EXPECT_EQ(count, static_cast<int>(std::size(kMalformed))) << "a fixture without a case";
  for (const Malformed& c : kMalformed) {
    const fs::path file = urdfDir() / c.file;
    try {
      importUrdf(file);
      ADD_FAILURE() << c.file << ": no error";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file(), file.string()) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.message().find(c.element), std::string::npos) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":" + std::to_string(c.line) + ": ", 0),
                0u)
          << e.what();
    }
  }
}

TEST(UrdfImport, MissingUrdfFileNamesIt) {
  try {
    importUrdf(urdfDir() / "no_such.urdf");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), (urdfDir() / "no_such.urdf").string());
    EXPECT_NE(e.message().find("cannot open URDF file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bondsim::scene
