// One malformed fixture per failure mode (tests/data/bad/), each asserting the exact message the
// user sees: the file, the key and the problem.
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "core/io/errors.hpp"
#include "core/scenario/instance.hpp"
#include "core/scenario/instance_json.hpp"
#include "core/scenario/scenario_json.hpp"

namespace aeos {
namespace {

std::string fixture(const std::string& name) { return std::string(AEOS_SOURCE_DIR) + "/tests/data/bad/" + name; }

std::string load_error(const std::string& name) {
  try {
    load_scenario_file(fixture(name));
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

std::string generate_error(const std::string& name) {
  try {
    generate_instance(load_scenario_file(fixture(name)), 10, 1);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

struct Case {
  const char* file;
  const char* message;  // everything after "<path>: "
};

class BadScenario : public ::testing::TestWithParam<Case> {};

TEST_P(BadScenario, IsRefusedWithAMessageNamingFileKeyAndProblem) {
  const Case& c = GetParam();
  EXPECT_EQ(load_error(c.file), fixture(c.file) + ": " + c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadScenario,
    ::testing::Values(
        Case{"altitude_zero.json", "key 'orbit.altitude_km': 0 is outside [150, 2000] (km, a low Earth orbit)"},
        Case{"altitude_negative.json", "key 'orbit.altitude_km': -600 is outside [150, 2000] (km, a low Earth orbit)"},
        Case{"altitude_string.json", "key 'orbit.altitude_km': expected a number, got a string"},
        Case{"inclination_200.json", "key 'orbit.inclination_deg': 200 is outside [0, 180] (deg)"},
        Case{"p_clouds_1_5.json", "key 'clouds.p_clouds': 1.5 is outside [0, 1] (fraction of cloudy cells)"},
        Case{"p_cn2_negative.json",
             "key 'turbulence.p_cn2': -0.1 is outside [0, 1] (fraction of cells above cn2_max)"},
        Case{"roll_max_100.json", "key 'agility.roll_max_deg': 100 is outside (0, 90) (deg)"},
        Case{"candidates_zero.json", "key 'targets.candidates_per_window': 0 is outside [1, 64]"},
        Case{"candidates_fraction.json", "key 'targets.candidates_per_window': expected an integer, got a number"},
        Case{"missing_p_clouds.json", "key 'clouds.p_clouds': missing"},
        Case{"unknown_key.json", "key 'clouds.p_cloud': unknown key"},
        Case{"unknown_group.json", "key 'weather': unknown key"},
        Case{"wrong_format.json",
             "key 'format': 'aeos-scenario/2' is not a format this build reads (expected 'aeos-scenario/1')"},
        Case{"clouds_not_object.json", "key 'clouds': expected an object, got a number"},
        Case{"period_too_long.json",
             "key 'observation_period_s': 6000 is outside (0, 5213.11057] (s, positive and at most 0.9 orbits so "
             "that each target has one pass)"},
        Case{"top_level_array.json", "the top level: expected an object, got an array"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      for (char& ch : name) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

TEST(BadScenarioText, MalformedJsonNamesTheFileAndWhere) {
  EXPECT_EQ(load_error("truncated.json"),
            fixture("truncated.json") +
                ": not valid JSON: parse error at line 18, column 16: syntax error while parsing object key - "
                "invalid string: missing closing quote; last read: '\"roll_max_d'; expected string literal");
  EXPECT_EQ(load_error("empty.json"),
            fixture("empty.json") +
                ": not valid JSON: parse error at line 1, column 1: syntax error while parsing value - unexpected end "
                "of input; expected '[', '{', or a literal");
  // JSON has no NaN; the parser refuses the token.
  EXPECT_EQ(load_error("nan.json"), fixture("nan.json") +
                                       ": not valid JSON: parse error at line 30, column 17: syntax error while "
                                       "parsing value - invalid literal; last read: '\"p_clouds\": N'");
  EXPECT_EQ(load_error("overflow.json"), fixture("overflow.json") + ": not valid JSON: number overflow parsing '1e999'");
  EXPECT_EQ(load_error("does_not_exist.json"),
            fixture("does_not_exist.json") + ": cannot open for reading (No such file or directory)");
}

TEST(BadScenarioGeneration, RefusesScenariosThatCannotHoldTheirWindows) {
  EXPECT_EQ(generate_error("window_min_too_long.json").substr(0, 64),
            "scenario 'default': key 'targets.window_min_s': 300.000000 s is ");
  EXPECT_NE(generate_error("period_shorter_than_window.json")
                .find("key 'observation_period_s': 100.000000 s is shorter than the longest window"),
            std::string::npos);
}

TEST(BadN, OutOfRangeTargetCountsAreRefused) {
  const Scenario s;
  EXPECT_THROW(generate_instance(s, 0, 1), InputError);
  EXPECT_THROW(generate_instance(s, -5, 1), InputError);
  EXPECT_THROW(generate_instance(s, kMaxTargets + 1, 1), InputError);
  try {
    generate_instance(s, 0, 1);
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "N = 0 is outside [1, 100000]");
  }
}

// Instance files: break a valid one in each way a loader must catch.
class BadInstance : public ::testing::Test {
 protected:
  Json good = instance_to_json(generate_instance(Scenario{}, 5, 3));
  std::string error_of(const Json& j) {
    try {
      instance_from_json(j, "inst.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "<no error>";
  }
};

TEST_F(BadInstance, EachBrokenFieldIsNamed) {
  Json j = good;
  j["format"] = "aeos-instance/9";
  EXPECT_EQ(error_of(j),
            "inst.json: key 'format': 'aeos-instance/9' is not a format this build reads (expected 'aeos-instance/1')");
  j = good;
  j["n_targets"] = 6;
  EXPECT_EQ(error_of(j), "inst.json: key 'targets': holds 5 targets but n_targets is 6");
  j = good;
  j["nodes"][4]["target"] = 7;
  EXPECT_EQ(error_of(j), "inst.json: key 'nodes[4].target': 7 is outside [0, 4]");
  j = good;
  j["nodes"][0]["t_s"] = j["targets"][0]["window_start_s"].get<double>() - 1.0;
  EXPECT_EQ(error_of(j), "inst.json: key 'nodes[0].t_s': outside the target's window minus the observation "
                         "duration (eq. 4b)");
  j = good;
  j["nodes"][2]["profit"] = "high";
  EXPECT_EQ(error_of(j), "inst.json: key 'nodes[2].profit': expected a number, got a string");
  j = good;
  j["scenario"]["clouds"]["p_clouds"] = 2.0;
  EXPECT_EQ(error_of(j), "inst.json: key 'scenario.clouds.p_clouds': 2 is outside [0, 1] (fraction of cloudy cells)");
  j = good;
  j["seed"] = -1;
  EXPECT_EQ(error_of(j), "inst.json: key 'seed': expected a non-negative integer, got an integer");
  j = good;
  j["weather"]["frame"]["pole"] = Json::array({0.0, 0.0, 2.0});
  EXPECT_EQ(error_of(j), "inst.json: key 'weather.frame.pole': expected a unit vector");
  j = good;
  j["orbit"]["period_s"] = 100.0;
  EXPECT_EQ(error_of(j), "inst.json: key 'orbit.period_s': does not match scenario.orbit.altitude_km");
  j = good;
  j["extra"] = 1;
  EXPECT_EQ(error_of(j), "inst.json: key 'extra': unknown key");
}

// Regression (fuzz_instance, tests/fuzz/corpus/instance/regress_target_without_nodes.json): an
// instance whose last targets had no candidate nodes loaded, and schedule_max_resolution then read
// inst.nodes[-1].
TEST_F(BadInstance, EveryTargetNeedsItsKCandidates) {
  Json j = good;
  for (int i = 0; i < 3; ++i) j["nodes"].erase(j["nodes"].size() - 1);
  EXPECT_EQ(error_of(j), "inst.json: key 'nodes': target 4 has 0 candidate nodes, expected 3 "
                         "(scenario.targets.candidates_per_window)");
  j = good;
  j["nodes"].erase(j["nodes"].size() - 1);
  EXPECT_EQ(error_of(j), "inst.json: key 'nodes': target 4 has 2 candidate nodes, expected 3 "
                         "(scenario.targets.candidates_per_window)");
  const std::string crash = std::string(AEOS_SOURCE_DIR) + "/tests/fuzz/corpus/instance/regress_target_without_nodes.json";
  try {
    load_instance_file(crash);
    ADD_FAILURE() << "loaded " << crash;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("candidate nodes, expected 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aeos
