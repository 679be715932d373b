// adrc/internal/vfp_block.hpp: loads a block of consecutive floats into
// registers with one instruction where the core allows it.
//
// The float controllers keep what step() reads in load order at the start of
// the object (internal::GatedBlock: the gate's bounds, then the controller's
// states and coefficients), so that on a Cortex-M4F/M7 one VLDM from the
// object's address fetches it all; GCC 12 emits one VLDR per value
// (docs/benchmarks.md). load_block<First, N>() copies a block of N floats: on
// Thumb-2 cores with a single-precision FPU, for the (First, N) pairs
// specialised below, with one VLDM into s<First> .. s<First + N - 1>
// (s2 .. s12 are caller-saved; order 2's 17 values reach s18, and the
// compiler saves s16 .. s21 with one VPUSH and one VPOP); everywhere else
// (host, Cortex-M0+, double, constant evaluation) as a plain copy. Both give
// the same values: only the loading differs. copy_block() copies a block of
// words the same way (one VLDM and one VSTM).
//
// ADRC_PORTABLE_FLOAT_PATH: defined to 1 (before the first adrc header, or
// with -DADRC_PORTABLE_FLOAT_PATH=1), the assembly is off on every core and
// both functions are plain C++: load_block() returns the block itself and the
// compiler loads what step() uses, copy_block() is an assignment. For a
// compiler version or register allocation other than the one the assembly is
// laid out for (GCC 12's; Clang accepts the same code). The two paths give the same bits
// (float_paths_target_test); docs/benchmarks.md has the cost of each. One
// value for the whole program: the controllers are inline functions, and
// translation units built with different values break the one-definition rule.
#pragma once

#include <cstddef>
#include <type_traits>

namespace adrc::internal {

/// A block from its values in order, one word at a time: each value's four
/// bytes copied into place (well defined for a trivially copyable block; the
/// compiler keeps the values in their registers). Not a bit_cast of an array,
/// which GCC lowers at -Os to a call of memcpy for the whole block.
template <typename Block, typename... V>
[[gnu::always_inline]] inline Block assemble(V... v) {
  static_assert(std::is_trivially_copyable_v<Block> && sizeof(Block) == sizeof...(V) * sizeof(float),
                "a block holds its floats and nothing else");
  Block out;
  unsigned char* bytes = reinterpret_cast<unsigned char*>(&out);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast): the block's bytes
  std::size_t offset = 0;
  ((__builtin_memcpy(bytes + offset, &v, sizeof(float)), offset += sizeof(float)), ...);  // NOLINT(cppcoreguidelines-pro-bounds-pointer-arithmetic)
  return out;
}

template <int First, std::size_t N>
struct VfpBlock {
  static constexpr bool kAvailable = false;
};

template <std::size_t N>
struct VfpCopy {
  static constexpr bool kAvailable = false;
};

#ifndef ADRC_PORTABLE_FLOAT_PATH
#define ADRC_PORTABLE_FLOAT_PATH 0  // NOLINT(cppcoreguidelines-macro-usage): a build option, tested by #if
#endif

#if !ADRC_PORTABLE_FLOAT_PATH && defined(__arm__) && defined(__thumb2__) && defined(__ARM_FP) && (__ARM_FP & 0x4)
// Each specialisation names its registers (GCC's explicit register variables
// are guaranteed only as operands of an asm statement, which is how they are
// used). The "m" operand tells the compiler which memory the VLDM reads.
#define ADRC_VFP_REG(n) register float v##n asm("s" #n)

template <>
struct VfpBlock<2, 11> {  // Adrc<float, 1>, Pidf<float, 1>: the gate and the block
  static constexpr bool kAvailable = true;
  template <typename Block>
  [[gnu::always_inline]] static Block load(const Block& b) {
    ADRC_VFP_REG(2); ADRC_VFP_REG(3); ADRC_VFP_REG(4); ADRC_VFP_REG(5); ADRC_VFP_REG(6); ADRC_VFP_REG(7); ADRC_VFP_REG(8);
    ADRC_VFP_REG(9); ADRC_VFP_REG(10); ADRC_VFP_REG(11); ADRC_VFP_REG(12);
    asm("vldm %11, {%0, %1, %2, %3, %4, %5, %6, %7, %8, %9, %10}"
        : "=t"(v2), "=t"(v3), "=t"(v4), "=t"(v5), "=t"(v6), "=t"(v7), "=t"(v8), "=t"(v9), "=t"(v10),
          "=t"(v11), "=t"(v12)
        : "r"(&b), "m"(b));
    return assemble<Block>(v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12);
  }
};

template <>
struct VfpBlock<2, 17> {  // Adrc<float, 2>, Pidf<float, 2>: the gate and the block
  static constexpr bool kAvailable = true;
  template <typename Block>
  [[gnu::always_inline]] static Block load(const Block& b) {
    ADRC_VFP_REG(2); ADRC_VFP_REG(3); ADRC_VFP_REG(4); ADRC_VFP_REG(5); ADRC_VFP_REG(6); ADRC_VFP_REG(7); ADRC_VFP_REG(8);
    ADRC_VFP_REG(9); ADRC_VFP_REG(10); ADRC_VFP_REG(11); ADRC_VFP_REG(12); ADRC_VFP_REG(13); ADRC_VFP_REG(14); ADRC_VFP_REG(15);
    ADRC_VFP_REG(16); ADRC_VFP_REG(17); ADRC_VFP_REG(18);
    asm("vldm %17, {%0, %1, %2, %3, %4, %5, %6, %7, %8, %9, %10, %11, %12, %13, %14, %15, %16}"
        : "=t"(v2), "=t"(v3), "=t"(v4), "=t"(v5), "=t"(v6), "=t"(v7), "=t"(v8), "=t"(v9), "=t"(v10),
          "=t"(v11), "=t"(v12), "=t"(v13), "=t"(v14), "=t"(v15), "=t"(v16), "=t"(v17), "=t"(v18)
        : "r"(&b), "m"(b));
    return assemble<Block>(v2, v3, v4, v5, v6, v7, v8, v9, v10, v11, v12, v13, v14, v15, v16, v17, v18);
  }
};

#undef ADRC_VFP_REG

// Copies of N words through s0 .. s<N-1> (caller-saved): one VLDM and one
// VSTM, whatever else holds the integer registers (copy_block()).
#define ADRC_VFP_COPY(n, list, ...)                                               \
  template <>                                                                     \
  struct VfpCopy<n> {                                                             \
    static constexpr bool kAvailable = true;                                      \
    template <typename Block>                                                     \
    static void copy(Block& dst, const Block& src) {                              \
      asm volatile("vldm %[s], {" list "}\n\tvstm %[d], {" list "}"               \
                   : "=m"(dst)                                                    \
                   : [d] "r"(&dst), [s] "r"(&src), "m"(src)                       \
                   : __VA_ARGS__);                                                \
    }                                                                             \
  };
ADRC_VFP_COPY(3, "s0-s2", "s0", "s1", "s2")
ADRC_VFP_COPY(4, "s0-s3", "s0", "s1", "s2", "s3")
ADRC_VFP_COPY(5, "s0-s4", "s0", "s1", "s2", "s3", "s4")
ADRC_VFP_COPY(6, "s0-s5", "s0", "s1", "s2", "s3", "s4", "s5")
ADRC_VFP_COPY(8, "s0-s7", "s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7")
#undef ADRC_VFP_COPY
#endif

/// True where load_block<First, T, Block>() loads with one VLDM.
template <int First, typename T, typename Block>
inline constexpr bool kVfpBlock =
    std::is_same_v<T, float> && VfpBlock<First, sizeof(Block) / sizeof(T)>::kAvailable;

/// `block` (a struct of T without padding, members in load order) for a
/// step's reads: where kVfpBlock, a copy loaded into s<First> onwards with
/// one VLDM and held in those registers (always inlined, so that no
/// optimisation level turns it into a copy through memory); elsewhere the
/// block itself (a reference: the compiler loads what it uses, and no copy
/// is made).
template <int First, typename T, typename Block>
[[nodiscard, gnu::always_inline]] constexpr std::conditional_t<kVfpBlock<First, T, Block>, Block, const Block&>
load_block(const Block& block) {
  static_assert(sizeof(Block) % sizeof(T) == 0, "a block holds values of T only");
  if constexpr (kVfpBlock<First, T, Block>) {
    if (!__builtin_is_constant_evaluated()) {
      return VfpBlock<First, sizeof(Block) / sizeof(T)>::load(block);
    }
  }
  return block;
}

/// dst = src for a trivially copyable block of whole words (parameters that
/// apply() installs): where the core has a single-precision FPU and the size
/// is specialised above, one VLDM and one VSTM (GCC copies such a struct
/// member by member when the integer registers are taken); elsewhere, and
/// in constant evaluation, a plain assignment. The same bytes either way.
template <typename Block>
constexpr void copy_block(Block& dst, const Block& src) {
  static_assert(std::is_trivially_copyable_v<Block>, "a block is copied as its bytes");
  constexpr std::size_t kWords = sizeof(Block) / 4;
  if constexpr (sizeof(Block) % 4 == 0 && VfpCopy<kWords>::kAvailable) {
    if (!__builtin_is_constant_evaluated()) {
      VfpCopy<kWords>::copy(dst, src);
      return;
    }
  }
  dst = src;
}

}  // namespace adrc::internal
