#include "tools/partgen/part_catalog.h"

#include "tools/partgen/irb1600_parts.h"
#include "tools/partgen/pendulum_parts.h"

namespace bondsim::partgen {

const std::vector<PartSpec>& part_catalog() {
  static const std::vector<PartSpec> parts{
      {"Base", "impact pendulum V2: clevis and post (Table 1's base in V2's base frame)", pendulum_base},
      {"Ground", "impact pendulum V2: ground block, surface x = 0", pendulum_ground},
      {"Pendulum", "impact pendulum V2: eye, pin and rod to the tip at y = 1000", pendulum_rod},
      {"IRB1600_X-120_m2004_rev0_01-1_Body0", "IRB 1600 body 0: base", irb1600_body0},
      {"IRB1600_X-120_m2004_rev0_01-7_Body1", "IRB 1600 body 1: turret", irb1600_body1},
      {"IRB1600_X-120_m2004_rev0_01-4_Body2", "IRB 1600 body 2: upper arm", irb1600_body2},
      {"IRB1600_X-120_m2004_rev0_01-5_Body3", "IRB 1600 body 3: elbow housing", irb1600_body3},
      {"IRB1600_X-120_m2004_rev0_01-3_Body4", "IRB 1600 body 4: forearm and wrist fork", irb1600_body4},
      {"IRB1600_X-120_m2004_rev0_01-2_Body5", "IRB 1600 body 5: wrist", irb1600_body5},
      {"IRB1600_X-120_m2004_rev0_01-6_Body6", "IRB 1600 body 6: flange", irb1600_body6},
  };
  return parts;
}

}  // namespace bondsim::partgen
