#include <gtest/gtest.h>

#include "core/scenario/scenario_json.hpp"

namespace aeos {
namespace {

std::string scenario_path(const std::string& name) { return std::string(AEOS_SOURCE_DIR) + "/scenarios/" + name; }

TEST(Scenario, DefaultsAreTableIAndMatchTheEmbeddedDefaultFile) {
  const Scenario d;
  EXPECT_EQ(d.orbit.altitude_km, 600.0);
  EXPECT_EQ(d.orbit.inclination_deg, 98.6);
  EXPECT_EQ(d.targets.side_km, 5.0);
  EXPECT_EQ(d.targets.observation_duration_s, 0.15);
  EXPECT_EQ(d.imaging.delta_max, 0.25);
  EXPECT_EQ(d.imaging.gsd_nadir_m, 0.5);
  EXPECT_EQ(d.turbulence.cn2_max, 5e-15);
  EXPECT_EQ(d.agility.roll_max_deg, 45.0);
  EXPECT_EQ(d.agility.pitch_max_deg, 45.0);
  EXPECT_EQ(d.agility.yaw_max_deg, 90.0);
  EXPECT_EQ(d.clouds.altitude_km, 10.0);
  EXPECT_EQ(d.clouds.cell_km, 2.0);
  EXPECT_EQ(d.turbulence.altitude_km, 20.0);
  EXPECT_EQ(d.turbulence.cell_km, 10.0);
  EXPECT_FALSE(find_error_in_scenario(d));
  EXPECT_EQ(default_scenario(), d);
  EXPECT_EQ(load_scenario_file(scenario_path("default.json")), d);
}

TEST(Scenario, ThePapersFourCases) {
  struct Expect {
    const char* file;
    double period, p_clouds, p_cn2;
  };
  for (const Expect& e : {Expect{"case1.json", 1623.79, 0.4, 0.2}, Expect{"case2.json", 977.95, 0.4, 0.2},
                          Expect{"case3.json", 1623.79, 0.6, 0.4}, Expect{"case4.json", 977.95, 0.6, 0.4}}) {
    const Scenario s = load_scenario_file(scenario_path(e.file));
    EXPECT_EQ(s.observation_period_s, e.period) << e.file;
    EXPECT_EQ(s.clouds.p_clouds, e.p_clouds) << e.file;
    EXPECT_EQ(s.turbulence.p_cn2, e.p_cn2) << e.file;
    Scenario same_as_default = s;
    same_as_default.name = "default";
    same_as_default.observation_period_s = Scenario{}.observation_period_s;
    same_as_default.orbit.arg_latitude0_deg = Scenario{}.orbit.arg_latitude0_deg;
    same_as_default.clouds.p_clouds = Scenario{}.clouds.p_clouds;
    same_as_default.turbulence.p_cn2 = Scenario{}.turbulence.p_cn2;
    EXPECT_EQ(same_as_default, Scenario{}) << e.file << " differs from the default beyond its case's keys";
  }
}

TEST(Scenario, JsonRoundTrip) {
  Scenario s;
  s.name = "x";
  s.clouds.p_clouds = 0.123456789012345;
  s.targets.candidates_per_window = 7;
  EXPECT_EQ(scenario_from_json(Json::parse(scenario_to_json(s).dump()), "mem"), s);
}

TEST(Scenario, ValidationNamesTheFirstBadKey) {
  Scenario s;
  s.clouds.cluster_km = 1.0;  // smaller than a cell
  EXPECT_EQ(find_error_in_scenario(s).value_or(""),
            "key 'clouds.cluster_km': 1 is outside [2, 1000] (km, at least one cell)");
  s = Scenario{};
  s.name = "";
  EXPECT_EQ(find_error_in_scenario(s).value_or(""), "key 'name': must not be empty");
  s = Scenario{};
  s.targets.window_min_s = 0.1;
  EXPECT_EQ(find_error_in_scenario(s).value_or(""),
            "key 'targets.window_min_s': must be at least targets.observation_duration_s");
}

}  // namespace
}  // namespace aeos
