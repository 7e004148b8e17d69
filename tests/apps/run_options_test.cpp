// parseRunOptions: every refused option is named in its message, and a channel name that is
// too long says so instead of being taken for a second model file
#include "run_options.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace bondsim::cli {
namespace {

// the message of parsing `args` for `command` (empty when accepted)
std::string refusal(const std::vector<std::string>& args, const std::string& command = "run") {
  RunOptions options;
  return parseRunOptions(command, args, options).value_or("");
}

const std::vector<std::string> kValueOptions{"--set",      "--t-end",           "--output-interval",
                                             "--max-step", "--initial-step",    "--rtol",
                                             "--atol",     "--jacobian",        "--out",
                                             "--plot",     "--plot-xy",         "--plot-size",
                                             "--fps",      "--connect-timeout", "--viewer-timeout",
                                             "--pace",     "--on-viewer-lost"};

TEST(RunOptions, AnOptionWithoutItsValueIsNamed) {
  for (const auto& option : kValueOptions) {
    EXPECT_EQ(refusal({"model.bgm", option}), "option " + option + " needs a value");
  }
}

TEST(RunOptions, ABadValueNamesItsOption) {
  const std::vector<std::pair<std::string, std::string>> bad{{"--set", "k"},
                                                             {"--t-end", "0"},
                                                             {"--output-interval", "-1"},
                                                             {"--max-step", "-1"},
                                                             {"--initial-step", "x"},
                                                             {"--rtol", "nan"},
                                                             {"--atol", "inf"},
                                                             {"--jacobian", "numeric"},
                                                             {"--fps", "0"},
                                                             {"--connect-timeout", "1e400"},
                                                             {"--viewer-timeout", "-2"},
                                                             {"--pace", "slow"},
                                                             {"--on-viewer-lost", "retry"}};
  for (const auto& [option, value] : bad) {
    const std::string message = refusal({"model.bgm", option, value});
    EXPECT_EQ(message.find(option), message.rfind("option ", 0) == 0 ? 7u : 0u)
        << option << " " << value << ": " << message;
    EXPECT_NE(message.find("'" + value + "'"), std::string::npos) << message;
  }
  EXPECT_EQ(refusal({"model.bgm", "--t-end", "0"}),
            "option --t-end expects a positive number, got '0'");
  EXPECT_EQ(refusal({"model.bgm", "--pace", "slow"}),
            "--pace expects realtime or fast, got 'slow'");
  // a timeout must fit its milliseconds
  EXPECT_EQ(refusal({"model.bgm", "--viewer-timeout", "1e300"}),
            "option --viewer-timeout expects at most 1000000 seconds, got '1e300'");
}

TEST(RunOptions, AnUnknownOptionIsNamedWithItsCommand) {
  EXPECT_EQ(refusal({"model.bgm", "--frobnicate"}),
            "unknown option '--frobnicate' for 'run' (see --help)");
  // run-only options are unknown to info
  EXPECT_EQ(refusal({"model.bgm", "--t-end", "1"}, "info"),
            "unknown option '--t-end' for 'info' (see --help)");
}

TEST(RunOptions, AChannelNameOverTheLimitSaysWhatIsWrongWithIt) {
  const std::string name(65, 'c');
  EXPECT_EQ(
      refusal({"--connect", name, "model.bgm"}),
      "--connect: the channel name '" + name + "' has 65 characters, more than the 64 allowed");
  // 64 characters are a channel name, and the model file still follows
  RunOptions options;
  EXPECT_FALSE(parseRunOptions("run", {"--connect", std::string(64, 'c'), "model.bgm"}, options));
  EXPECT_EQ(options.channel, std::string(64, 'c'));
  EXPECT_EQ(options.model, "model.bgm");
}

TEST(RunOptions, ASecondModelFileIsRefused) {
  EXPECT_EQ(refusal({"a.bgm", "b.bgm"}), "unexpected argument 'b.bgm': one model file only");
}

TEST(RunOptions, AllowNonfiniteIsARunOption) {
  RunOptions options;
  EXPECT_FALSE(parseRunOptions("run", {"model.bgm", "--allow-nonfinite"}, options));
  EXPECT_TRUE(options.allowNonfinite);
  EXPECT_EQ(refusal({"model.bgm", "--allow-nonfinite"}, "info"),
            "unknown option '--allow-nonfinite' for 'info' (see --help)");
}

TEST(RunOptions, EnergyIsARunOption) {
  RunOptions options;
  EXPECT_FALSE(options.energy);
  EXPECT_FALSE(parseRunOptions("run", {"model.bgm", "--energy"}, options));
  EXPECT_TRUE(options.energy);
  EXPECT_EQ(refusal({"model.bgm", "--energy"}, "info"),
            "unknown option '--energy' for 'info' (see --help)");
}

}  // namespace
}  // namespace bondsim::cli
