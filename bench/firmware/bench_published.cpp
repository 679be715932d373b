// bench/firmware/bench_published.cpp: the step paths through
// adrc::Published<Ctrl> (adrc/published.hpp) for bench_firmware.cpp's
// op=published_step, op=publish and op=published_take_step lines: the step
// with nothing published, main's publish_set(), and publish_set() + the
// step that takes it. A translation unit of its own, so that these copies
// of the steps leave GCC's inlining of bench_firmware.cpp's step paths as
// it is.
#include <cstdint>

#include "adrc/adrc.hpp"
#include "adrc/pidf.hpp"
#include "adrc/published.hpp"
#include "adrc/q15_controllers.hpp"

using adrc::Q15;

extern "C" {
#define ADRC_BENCH_PUBLISHED(name, type, S, in, out)                                              \
  [[gnu::noipa]] S adrc_bench_pstep_##name(void* c, S r, S y) {                                    \
    return out(static_cast<adrc::Published<type>*>(c)->step(in(r), in(y)));                        \
  }                                                                                               \
  [[gnu::noipa]] int adrc_bench_publish_##name(void* c, const void* set) {                         \
    using Set = adrc::Designed<type::Coefficients>;                                                \
    return static_cast<int>(static_cast<adrc::Published<type>*>(c)->publish_set(*static_cast<const Set*>(set))); \
  }                                                                                               \
  [[gnu::noipa]] int adrc_bench_publish_step_##name(void* c, const void* set) {                    \
    using Set = adrc::Designed<type::Coefficients>;                                                \
    auto* p = static_cast<adrc::Published<type>*>(c);                                              \
    const int st = static_cast<int>(p->publish_set(*static_cast<const Set*>(set)));                \
    g_published_sink_##name = out(p->step(in(g_published_r_##name), in(g_published_y_##name)));     \
    return st;                                                                                    \
  }
#define ADRC_BENCH_SAME(v) (v)
#define ADRC_BENCH_Q15_IN(v) Q15::from_raw(v)
#define ADRC_BENCH_Q15_OUT(v) (v).raw()
#define ADRC_BENCH_PUBLISHED_DATA(name, S) \
  volatile S g_published_sink_##name{};   \
  S g_published_r_##name{}, g_published_y_##name{};
ADRC_BENCH_PUBLISHED_DATA(adrc1_float, float)
ADRC_BENCH_PUBLISHED_DATA(adrc2_float, float)
ADRC_BENCH_PUBLISHED_DATA(pidf1_float, float)
ADRC_BENCH_PUBLISHED_DATA(pidf2_float, float)
ADRC_BENCH_PUBLISHED_DATA(adrc1_q15, std::int16_t)
ADRC_BENCH_PUBLISHED_DATA(adrc2_q15, std::int16_t)
ADRC_BENCH_PUBLISHED_DATA(pidf1_q15, std::int16_t)
ADRC_BENCH_PUBLISHED_DATA(pidf2_q15, std::int16_t)
ADRC_BENCH_PUBLISHED(adrc1_float, adrc::Adrc1f, float, ADRC_BENCH_SAME, ADRC_BENCH_SAME)
ADRC_BENCH_PUBLISHED(adrc2_float, adrc::Adrc2f, float, ADRC_BENCH_SAME, ADRC_BENCH_SAME)
ADRC_BENCH_PUBLISHED(pidf1_float, adrc::Pidf1f, float, ADRC_BENCH_SAME, ADRC_BENCH_SAME)
ADRC_BENCH_PUBLISHED(pidf2_float, adrc::Pidf2f, float, ADRC_BENCH_SAME, ADRC_BENCH_SAME)
ADRC_BENCH_PUBLISHED(adrc1_q15, adrc::Q15Adrc<1>, std::int16_t, ADRC_BENCH_Q15_IN, ADRC_BENCH_Q15_OUT)
ADRC_BENCH_PUBLISHED(adrc2_q15, adrc::Q15Adrc<2>, std::int16_t, ADRC_BENCH_Q15_IN, ADRC_BENCH_Q15_OUT)
ADRC_BENCH_PUBLISHED(pidf1_q15, adrc::Q15Pidf<1>, std::int16_t, ADRC_BENCH_Q15_IN, ADRC_BENCH_Q15_OUT)
ADRC_BENCH_PUBLISHED(pidf2_q15, adrc::Q15Pidf<2>, std::int16_t, ADRC_BENCH_Q15_IN, ADRC_BENCH_Q15_OUT)
#undef ADRC_BENCH_PUBLISHED
#undef ADRC_BENCH_PUBLISHED_DATA
}  // extern "C"
