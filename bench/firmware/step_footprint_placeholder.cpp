// The footprints of the first link (step_footprint.hpp): zero, never printed.
#include "step_footprint.hpp"

namespace adrc::bench {

const StepFootprint kStepFootprints[kStepPaths] = {
    {"adrc1_float", 0, 0}, {"adrc2_float", 0, 0}, {"pidf1_float", 0, 0},  {"pidf2_float", 0, 0},
    {"adrc1_q15", 0, 0},   {"adrc2_q15", 0, 0},   {"pidf1_q15", 0, 0},    {"pidf2_q15", 0, 0},
    {"exact1_q15", 0, 0},  {"exact2_q15", 0, 0},  {"adrc2x_q15", 0, 0},   {"adrc1_q15c", 0, 0},
    {"adrc2_q15c", 0, 0},  {"pidf1_q15c", 0, 0},  {"pidf2_q15c", 0, 0},   {"exact1_q15c", 0, 0},
    {"exact2_q15c", 0, 0}, {"adrc2x_q15c", 0, 0}, {"cmsis_q15", 0, 0},
    {"dadrc1_float", 0, 0}, {"dadrc2_float", 0, 0}, {"dadrc1_q15", 0, 0}, {"dadrc2_q15", 0, 0},
#if ADRC_BENCH_DOUBLE
    {"adrc1_double", 0, 0}, {"adrc2_double", 0, 0}, {"pidf1_double", 0, 0}, {"pidf2_double", 0, 0},
#endif
};

}  // namespace adrc::bench
