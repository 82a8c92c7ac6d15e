#pragma once
// A small hand-written results.csv with known numbers, shaped like `slungsim sweep`'s output:
// a numeric x whose text order differs from its numeric order (0.1, 10, 9), a numeric hue, a
// quoted list-valued key, a diverged and a rod-limit run, and empty (null) metric cells.

#include <string>

namespace slungsim::testing {

inline const char* kSweepResultsCsv =
    "id,index,payload.rod_length_m,controller.gains.k_alpha_m_s_rad,wind.gusts.0.amplitude_m_s,"
    "seed,status,simulated_time_s,alpha_peak_rad,stop1_settling_time_s\n"
    "a0,0,0.1,0,\"[4, 0, 0]\",1,completed,20,1.0,2.5\n"
    "a1,1,0.1,0,\"[4, 0, 0]\",2,completed,20,2.0,3.5\n"
    "a2,2,0.1,0,\"[4, 0, 0]\",3,completed,20,6.0,\n"
    "b0,3,0.1,1,\"[12, 0, 0]\",1,completed,20,0.5,1.0\n"
    "b1,4,0.1,1,\"[12, 0, 0]\",2,diverged,3.2,,\n"
    "c0,5,10,0,\"[4, 0, 0]\",1,completed,20,4.0,4.0\n"
    "c1,6,10,0,\"[4, 0, 0]\",2,completed,20,8.0,\n"
    "d0,7,9,1,\"[12, 0, 0]\",1,completed,20,0.25,0.75\n"
    "d1,8,9,1,\"[12, 0, 0]\",2,rod_limit_hit,20,,\n";

}  // namespace slungsim::testing
