// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Reading and checking scenario files (docs/scenario_language.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "loopbench/scenarios/scenario.h"

namespace loopbench::scenarios {

/// One problem in a scenario file.
struct Diagnostic {
  SourceMark where;
  std::string message;
  /// "file:line:column: message".
  std::string ToString() const;
};

/// Values that replace a scenario's parameter defaults, as text in the scenario language:
/// "40", "right", "{from: 32, to: 184}".
using ParameterOverrides = std::map<std::string, std::string>;

/// Parses a scenario file (a free scenario, a type template, or a route file that `extends` a
/// type) without looking at the map. Every problem found is appended to `diagnostics`; the
/// returned scenario is only meaningful when none was added.
Scenario ParseScenarioFile(const std::filesystem::path& file, std::vector<Diagnostic>* diagnostics,
                           const ParameterOverrides& overrides = {});

/// ParseScenarioFile that throws the problems it finds.
/// @throws InputError with the first problem's place and every problem in the reason.
Scenario LoadScenario(const std::filesystem::path& file, const ParameterOverrides& overrides = {});

/// Everything `loopbench validate` checks: the file parses, its town and route exist, every
/// placement lands on a lane that exists, every trigger can fire on the route, no two actors
/// overlap at spawn, parameters sample. The map checks use `seed` for the sampled values.
/// Returns every problem; empty when the file is good.
std::vector<Diagnostic> ValidateScenarioFile(const std::filesystem::path& file,
                                             std::uint64_t seed = 0);

/// ValidateScenarioFile over many files, loading each town once.
class ScenarioValidator {
 public:
  ScenarioValidator();
  ~ScenarioValidator();
  std::vector<Diagnostic> Validate(const std::filesystem::path& file, std::uint64_t seed = 0);
  /// Checks a scenario already parsed (e.g. a suite route's), with its own file in messages.
  std::vector<Diagnostic> Check(const Scenario& scenario, std::uint64_t seed = 0);

 private:
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

/// Folder of the built-in type templates (scenarios/types).
std::filesystem::path ScenarioTypesDir();
/// Names of the built-in types (file stems under ScenarioTypesDir()), sorted.
std::vector<std::string> ScenarioTypeNames();
/// The template file of a built-in type. @throws InputError naming the known types.
std::filesystem::path ScenarioTypeFile(const std::string& type);

/// One child element of a Bench2Drive `<scenario>`: its tag and attributes.
struct XmlParameter {
  std::string tag;
  std::map<std::string, std::string> attributes;
};

/// Maps a Bench2Drive route's `<scenario>` children onto the type's parameters: `<x value=v/>`
/// gives x = "v", `<x from=a to=b/>` gives x_min = "a" and x_max = "b" (an interval Bench2Drive
/// draws from anew for every spawn), a location `<x x= y= z=/>` gives
/// x_x and x_y, converted to the net frame with `net_offset`. `trigger_point` is left out (it
/// positions T). Tags the Bench2Drive code ignores, or that the type does not take, are
/// reported in `ignored` and left out, as Bench2Drive does.
ParameterOverrides MapBench2DriveParameters(const std::string& type,
                                            const std::vector<XmlParameter>& children,
                                            Vec2 net_offset, std::vector<std::string>* ignored);

/// One of Bench2Drive's 23 weathers (leaderboard/data/weather.xml), constant over the route.
struct Weather {
  int id{0};
  double cloudiness{0.0};              ///< %.
  double precipitation{0.0};           ///< %.
  double precipitation_deposits{0.0};  ///< %.
  double wetness{0.0};                 ///< %.
  double wind_intensity{0.0};          ///< %.
  double sun_azimuth_angle{0.0};       ///< deg.
  double sun_altitude_angle{0.0};      ///< deg; negative: night.
  double fog_density{0.0};             ///< %.
};

/// The 23 weathers in id order (0, 1, 2, 3, 5, ... 26).
const std::vector<Weather>& Bench2DriveWeathers();
/// The weather with this id, or nullptr.
const Weather* FindWeather(int id);

}  // namespace loopbench::scenarios
