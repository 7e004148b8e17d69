// the .deb that cpack makes, unpacked into a scratch root by the deb_package_build fixture
#include <gtest/gtest.h>

#include <QFileInfo>
#include <QMimeDatabase>
#include <cstdlib>
#include <filesystem>

#include "closed_forms.h"
#include "csv_table.h"
#include "library_folder.h"
#include "run_process.h"
#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using bondsim::testing::runProcess;

const fs::path kPackage = fs::path(PACKAGE_DIR) / "bondsim.deb";
const fs::path kRoot = fs::path(PACKAGE_DIR) / "root";
const fs::path kPrefix = kRoot / "usr";
const fs::path kShare = kPrefix / "share" / "bondsim";

// a field of the package's control file
std::string controlField(const std::string& field) {
  const auto r = runProcess("/usr/bin/dpkg-deb", {"-f", kPackage.string(), field});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return r.output;
}

TEST(DebPackage, DependsOnDebianRuntimePackagesOnly) {
  const std::string depends = controlField("Depends");
  // dpkg-shlibdeps names the packages of the shared libraries the programs link
  for (const char* runtime : {"libsundials-ida6", "libqt6widgets6", "libvtk9.1", "libpugixml1v5",
                              "libavcodec59", "libc6"}) {
    EXPECT_NE(depends.find(runtime), std::string::npos) << runtime << " in " << depends;
  }
  EXPECT_EQ(depends.find("-dev"), std::string::npos) << depends;
  EXPECT_EQ(controlField("Package"), "bondsim\n");
}

TEST(DebPackage, InstalledCliRunsAnInstalledExample) {
  const fs::path cli = kPrefix / "bin" / "bondsim-cli";
  ASSERT_TRUE(fs::exists(cli));
  const fs::path csv = fs::path(PACKAGE_DIR) / "rlc.csv";
  fs::remove(csv);
  const auto r = runProcess(cli.string(), {"run", (kShare / "models/examples/rlc.bgm").string(),
                                           "--out", csv.string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // L q'' + R q' + q / C = U0 from 1 ms on; uC = q / C
  const double R = 10, L = 0.01, C = 1e-4, U0 = 1, ton = 0.001;
  const auto t = bondsim::testing::readCsvTable(csv.string());
  ASSERT_EQ(t["time"].size(), 601u);
  const double err = bondsim::testing::maxError(t, "uC", [&](double x) {
    return bondsim::testing::stepResponse(L, R, 1 / C, U0, ton, x) / C;
  });
  EXPECT_LT(err, 1e-5) << err;
}

TEST(DebPackage, InstalledCliDrawsPlotsWithItsInstalledModule) {
  // the module lies in lib/<multiarch>/bondsim/; the CLI finds it from its own bin/
  bool installed = false;
  for (const auto& entry : fs::recursive_directory_iterator(kPrefix / "lib")) {
    installed = installed || (entry.path().filename() == "libbondsim_cli_plot.so" &&
                              entry.path().parent_path().filename() == "bondsim");
  }
  ASSERT_TRUE(installed);
  const fs::path png = fs::path(PACKAGE_DIR) / "rlc.png";
  fs::remove(png);
  const auto r = runProcess(
      (kPrefix / "bin" / "bondsim-cli").string(),
      {"run", (kShare / "models/examples/rlc.bgm").string(), "--out",
       (fs::path(PACKAGE_DIR) / "rlc-plot.csv").string(), "--plot", png.string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST(DebPackage, InstalledExampleFindsTheInstalledLibrary) {
  // hierarchical_vector.bgm names <library path="../library">: share/bondsim/models/library
  const fs::path csv = fs::path(PACKAGE_DIR) / "hierarchical.csv";
  const auto r = runProcess((kPrefix / "bin" / "bondsim-cli").string(),
                            {"run", (kShare / "models/examples/hierarchical_vector.bgm").string(),
                             "--out", csv.string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // A: m = 1, b = 1, k = 50, a step of 5 N at 0.2 s
  const auto t = bondsim::testing::readCsvTable(csv.string());
  EXPECT_LT(
      bondsim::testing::maxError(
          t, "x1", [](double x) { return bondsim::testing::stepResponse(1, 1, 50, 5, 0.2, x); }),
      1e-5);
}

TEST(DebPackage, InstalledModellerUsesTheInstalledLibrary) {
  const QString bin = QString::fromStdString((kPrefix / "bin").string());
  const QString library = bondsim::modeller::libraryFolderFor(bin, "not-installed");
  EXPECT_EQ(library.toStdString(), (kShare / "models" / "library").lexically_normal().string());
  EXPECT_TRUE(QFileInfo(library + "/Oscillator.bgc").isFile());
  // a program outside an installation falls back
  EXPECT_EQ(bondsim::modeller::libraryFolderFor(PACKAGE_DIR, "fallback").toStdString(), "fallback");
}

TEST(DebPackage, DesktopFilesIconsAndManPagesAreInstalled) {
  for (const char* gui : {"bondsim", "bondsim3d"}) {
    const fs::path desktop = kPrefix / "share/applications" / (std::string(gui) + ".desktop");
    ASSERT_TRUE(fs::exists(desktop)) << desktop;
    const auto v = runProcess("/usr/bin/desktop-file-validate", {desktop.string()});
    EXPECT_EQ(v.exitCode, 0) << v.output;
    EXPECT_EQ(v.output, "") << v.output;
    EXPECT_TRUE(
        fs::exists(kPrefix / "share/icons/hicolor/scalable/apps" / (std::string(gui) + ".svg")));
  }
  // help2man's pages carry each program's options
  for (const auto& [program, option] :
       {std::pair{"bondsim-cli", "t\\-end"}, std::pair{"bondsim3d", "record"},
        std::pair{"bondsim", "library"}}) {
    const fs::path page = kPrefix / "share/man/man1" / (std::string(program) + ".1");
    const std::string text = bondsim::testing::readText(page.string());
    EXPECT_NE(text.find(".SH NAME"), std::string::npos) << page;
    EXPECT_NE(text.find(option), std::string::npos) << page << " lacks " << option;
  }
  EXPECT_TRUE(fs::exists(kPrefix / "share/doc/bondsim/README.md"));
  EXPECT_TRUE(fs::exists(kShare / "models/robotino/Projects/Robotino.xml"));
}

TEST(DebPackage, FileTypesAreKnownByName) {
  // Qt reads the installed shared-mime-info package when its folder is on XDG_DATA_DIRS
  ASSERT_TRUE(fs::exists(kPrefix / "share/mime/packages/bondsim.xml"));
  setenv("XDG_DATA_DIRS", ((kPrefix / "share").string() + ":/usr/share").c_str(), 1);
  QMimeDatabase db;
  const auto byName = [&](const fs::path& f) {
    return db.mimeTypeForFile(QString::fromStdString(f.string())).name().toStdString();
  };
  EXPECT_EQ(byName(kShare / "models/examples/rlc.bgm"), "application/x-bondsim-model");
  EXPECT_EQ(byName(kShare / "models/library/Oscillator.bgc"), "application/x-bondsim-component");
}

TEST(DebPackage, FileTypesAreKnownByRootElement) {
  // what dpkg's trigger does on a real install: the database made from the packages
  const fs::path mime = kPrefix / "share/mime";
  const auto update = runProcess("/usr/bin/update-mime-database", {mime.string()});
  ASSERT_EQ(update.exitCode, 0) << update.output;
  // copies without a telling name: only their content (the root element) can decide
  const fs::path dir = fs::path(PACKAGE_DIR) / "unnamed";
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> files{
      {"models/robotino/Projects/Robotino.xml", "application/x-bondsim-scene+xml"},
      {"models/robotino/Robots/Robotino.xml", "application/x-bondsim-scene+xml"},
      {"models/robotino/Objects/Ground.xml", "application/x-bondsim-scene+xml"},
      {"models/examples/rlc.bgm", "application/x-bondsim-model"},
      {"models/library/Oscillator.bgc", "application/x-bondsim-component"}};
  for (size_t i = 0; i < files.size(); ++i) {
    const fs::path copy = dir / ("file" + std::to_string(i));
    fs::copy_file(kShare / files[i].first, copy, fs::copy_options::overwrite_existing);
    // GIO, the file type look-up of the desktop, on the installed database
    const auto r = runProcess(
        "/usr/bin/env", {"XDG_DATA_DIRS=" + (kPrefix / "share").string() + ":/usr/share",
                         "/usr/bin/gio", "info", "-a", "standard::content-type", copy.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("standard::content-type: " + files[i].second + "\n"), std::string::npos)
        << files[i].first << ": " << r.output;
  }
}

}  // namespace
