// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/common/camera.h"

namespace loopbench {

std::vector<CameraSpec> Bench2DriveCameraRig() {
  // Bench2DriveZoo's uniad/vad agents and tools/data_collect.py use exactly these.
  return {
      {"CAM_FRONT", 0.80, 0.0, 1.60, 0.0, 0.0, 0.0, 1600, 900, 70.0},
      {"CAM_FRONT_LEFT", 0.27, -0.55, 1.60, 0.0, 0.0, -55.0, 1600, 900, 70.0},
      {"CAM_FRONT_RIGHT", 0.27, 0.55, 1.60, 0.0, 0.0, 55.0, 1600, 900, 70.0},
      {"CAM_BACK", -2.0, 0.0, 1.60, 0.0, 0.0, 180.0, 1600, 900, 110.0},
      {"CAM_BACK_LEFT", -0.32, -0.55, 1.60, 0.0, 0.0, -110.0, 1600, 900, 70.0},
      {"CAM_BACK_RIGHT", -0.32, 0.55, 1.60, 0.0, 0.0, 110.0, 1600, 900, 70.0},
  };
}

}  // namespace loopbench
