// Perfect-gas flow constants of the orifice equation, computed from k and R
// (MODEL.md 1.1; never typed in):
//   C1  = sqrt( k/R * (2/(k+1))^((k+1)/(k-1)) )    choked-flow coefficient  [sqrt(K)*s/m]
//   C2  = sqrt( k/R * 2/(k-1) )                     subsonic coefficient     [sqrt(K)*s/m]
//   Pcr = (2/(k+1))^(k/(k-1))                       critical pressure ratio  [-]
#pragma once

namespace blocksim::pneumatic {

struct GasConstants {
  double k;    // ratio of specific heats [-]
  double R;    // specific gas constant [J/(kg K)]
  double C1;
  double C2;
  double Pcr;
};

GasConstants gas_constants(double k, double R);

}  // namespace blocksim::pneumatic
