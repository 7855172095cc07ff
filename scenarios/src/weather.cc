// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Bench2Drive's 23 weathers, as leaderboard/data/weather.xml gives them (both keyframes equal).
#include "loopbench/scenarios/scenario_file.h"

namespace loopbench::scenarios {

const std::vector<Weather>& Bench2DriveWeathers() {
  // id, cloudiness, precipitation, deposits, wetness, wind, sun azimuth, sun altitude, fog.
  static const std::vector<Weather> kWeathers = {
      {0, 5, 0, 0, 0, 10, -1, 90, 2},           {1, 5, 0, 0, 0, 10, -1, 15, 2},
      {2, 20, 30, 50, 0, 30, -1, 45, 3},        {3, 60, 60, 60, 0, 60, -1, 45, 3},
      {5, 80, 0, 50, 20, 10, -1, 45, 3},        {6, 5, 0, 50, 0, 10, -1, 15, 10},
      {7, 5, 0, 0, 0, 10, -1, 45, 2},           {8, 100, 100, 90, 0, 100, -1, 45, 7},
      {9, 70, 60, 60, 0, 60, -1, 45, 50},       {10, 40, 100, 90, 0, 100, -1, 0, 7},
      {11, 100, 60, 60, 0, 60, -1, 45, 50},     {12, 5, 0, 0, 0, 10, -1, 45, 50},
      {13, 5, 0, 0, 0, 10, -1, 15, 50},         {14, 100, 100, 50, 50, 100, -1, 45, 10},
      {15, 100, 50, 100, 80, 80, -1, 45, 10},   {18, 40, 0, 50, 0, 10, -1, 15, 2},
      {19, 40, 0, 50, 0, 10, -1, -90, 2},       {20, 60, 30, 50, 60, 30, -1, -90, 3},
      {21, 100, 100, 90, 100, 100, -1, -90, 3}, {22, 5, 0, 0, 0, 10, -1, -90, 60},
      {23, 80, 60, 60, 80, 60, -1, -90, 60},    {25, 100, 100, 90, 100, 100, -1, -90, 100},
      {26, 50, 0, 0, 0, 0, 0, 70, 0},
  };
  return kWeathers;
}

const Weather* FindWeather(int id) {
  for (const Weather& weather : Bench2DriveWeathers()) {
    if (weather.id == id) return &weather;
  }
  return nullptr;
}

}  // namespace loopbench::scenarios
