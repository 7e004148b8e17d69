// switches LC_NUMERIC to a decimal-comma locale for a test, building one with localedef if needed
#pragma once

#include <clocale>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace bondsim::test_support {

/// Builds de_DE.UTF-8 under the build tree with localedef and points LOCPATH at it;
/// false when that is not possible on this machine.
inline bool provideGermanLocale() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(BONDSIM_BINARY_DIR) / "test-locales";
  const fs::path target = dir / "de_DE.UTF-8";
  if (!fs::exists(target / "LC_NUMERIC")) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    const std::string command =
        "localedef -i de_DE -f UTF-8 '" + target.string() + "' >/dev/null 2>&1";
    [[maybe_unused]] const int status = std::system(command.c_str());
    if (!fs::exists(target / "LC_NUMERIC")) return false;
  }
  return setenv("LOCPATH", dir.c_str(), 1) == 0;
}

/// Sets a decimal-comma LC_NUMERIC for its lifetime (active() tells whether it could).
class CommaLocale {
 public:
  CommaLocale() : saved_(std::setlocale(LC_NUMERIC, nullptr)) {
    if (!tryAll() && provideGermanLocale()) tryAll();
  }
  ~CommaLocale() { std::setlocale(LC_NUMERIC, saved_.c_str()); }
  CommaLocale(const CommaLocale&) = delete;
  CommaLocale& operator=(const CommaLocale&) = delete;
  /// True when a decimal-comma locale is in effect.
  bool active() const { return active_; }

 private:
  bool tryAll() {
    for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "fr_FR.UTF-8", "fr_FR.utf8"}) {
      if (std::setlocale(LC_NUMERIC, name) != nullptr) {
        active_ = true;
        return true;
      }
    }
    return false;
  }

  std::string saved_;
  bool active_ = false;
};

}  // namespace bondsim::test_support
