// uf2_check: checks a UF2 file against the image it was made from, the way
// the RP2040 bootrom reads it (datasheet 2.8.4.2): 512-byte blocks, the three
// magics, the family-ID flag and ID, 256-byte payloads at contiguous
// addresses from the base, block numbers 0..n-1 with count n, the whole
// image inside [base, limit), payload equal to the image (zero-padded).
//   uf2_check <file.uf2> <image.bin> <base> <limit> <family-id>
//   uf2_check --self-test <file.uf2> <image.bin> <base> <limit> <family-id>
// --self-test also damages copies of the file in each of those ways and
// fails unless every damaged copy is rejected. A host test of the build.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace {

using Bytes = std::vector<std::uint8_t>;

struct Expected {
  std::uint32_t base;
  std::uint32_t limit;
  std::uint32_t family;
};

std::uint32_t le32(const Bytes& bytes, std::size_t at) {
  return static_cast<std::uint32_t>(bytes[at]) | static_cast<std::uint32_t>(bytes[at + 1]) << 8 |
         static_cast<std::uint32_t>(bytes[at + 2]) << 16 |
         static_cast<std::uint32_t>(bytes[at + 3]) << 24;
}

std::string field_error(std::size_t block, const char* field, std::uint32_t got, std::uint32_t want) {
  char text[160];
  std::snprintf(text, sizeof(text), "block %zu: %s is 0x%08x, expected 0x%08x", block, field,
                static_cast<unsigned>(got), static_cast<unsigned>(want));
  return text;
}

// Empty if the file is valid, else the first problem found.
std::string check(const Bytes& uf2, const Bytes& image, const Expected& expected) {
  if (uf2.empty() || uf2.size() % 512 != 0) return "size is not a positive multiple of 512";
  const std::size_t count = uf2.size() / 512;
  if (count != (image.size() + 255) / 256) return "block count does not match the image size";
  for (std::size_t n = 0; n < count; ++n) {
    const std::size_t at = n * 512;
    const struct {
      const char* name;
      std::size_t offset;
      std::uint32_t want;
    } fields[] = {
        {"magic start 0", 0, 0x0A324655},
        {"magic start 1", 4, 0x9E5D5157},
        {"target address", 12, expected.base + static_cast<std::uint32_t>(256 * n)},
        {"payload size", 16, 256},
        {"block number", 20, static_cast<std::uint32_t>(n)},
        {"number of blocks", 24, static_cast<std::uint32_t>(count)},
        {"family ID", 28, expected.family},
        {"magic end", 508, 0x0AB16F30},
    };
    for (const auto& field : fields) {
      const std::uint32_t got = le32(uf2, at + field.offset);
      if (got != field.want) return field_error(n, field.name, got, field.want);
    }
    const std::uint32_t flags = le32(uf2, at + 8);
    if ((flags & 0x00002000U) == 0U) return field_error(n, "flags (family-ID bit)", flags, 0x2000);
    if ((flags & 0x00000001U) != 0U) return field_error(n, "flags (not-main-flash bit)", flags, 0x2000);
    if (static_cast<std::uint64_t>(le32(uf2, at + 12)) + 256 > expected.limit) {
      return field_error(n, "target address (past the limit)", le32(uf2, at + 12), expected.limit);
    }
    for (std::size_t i = 0; i < 476; ++i) {
      const std::size_t offset = 256 * n + i;
      const std::uint8_t want = (i < 256 && offset < image.size()) ? image[offset] : 0;
      if (uf2[at + 32 + i] != want) {
        return "block " + std::to_string(n) + ": data byte " + std::to_string(i) +
               (i < 256 ? " differs from the image" : " (padding) is not zero");
      }
    }
  }
  return {};
}

bool read_file(const char* path, Bytes& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

// Each damage must make check() fail; returns the number that did not.
int self_test(const Bytes& uf2, const Bytes& image, const Expected& expected) {
  const auto poke = [](Bytes& b, std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  };
  const std::size_t last = uf2.size() - 512;
  const struct {
    const char* name;
    std::function<void(Bytes&)> damage;
  } cases[] = {
      {"truncated", [](Bytes& b) { b.resize(b.size() - 1); }},
      {"bad magic 0", [&](Bytes& b) { poke(b, 0, 0x0A324654); }},
      {"bad magic 1", [&](Bytes& b) { poke(b, last + 4, 0); }},
      {"bad end magic", [&](Bytes& b) { poke(b, last + 508, 0); }},
      {"no family flag", [&](Bytes& b) { poke(b, 8, 0); }},
      {"wrong family", [&](Bytes& b) { poke(b, last + 28, 0xe48bff57); }},
      {"address gap", [&](Bytes& b) { poke(b, last + 12, le32(b, last + 12) + 256); }},
      {"payload 476", [&](Bytes& b) { poke(b, 16, 476); }},
      {"block number", [&](Bytes& b) { poke(b, last + 20, 0); }},
      {"block count", [&](Bytes& b) { poke(b, 24, le32(b, 24) + 1); }},
      {"data flipped", [&](Bytes& b) { b[32] ^= 0x01; }},
      {"padding set", [&](Bytes& b) { b[32 + 300] = 1; }},
  };
  int missed = 0;
  for (const auto& c : cases) {
    Bytes damaged = uf2;
    c.damage(damaged);
    const std::string error = check(damaged, image, expected);
    std::printf("  damage '%s': %s\n", c.name, error.empty() ? "NOT DETECTED" : error.c_str());
    missed += error.empty() ? 1 : 0;
  }
  const std::string error = check(uf2, image, Expected{expected.base, expected.base + 255, expected.family});
  std::printf("  limit below the image: %s\n", error.empty() ? "NOT DETECTED" : error.c_str());
  return missed + (error.empty() ? 1 : 0);
}

}  // namespace

int main(int argc, char** argv) {
  const bool self = argc == 7 && std::strcmp(argv[1], "--self-test") == 0;
  if (argc != 6 && !self) {
    std::fprintf(stderr, "usage: uf2_check [--self-test] <file.uf2> <image.bin> <base> <limit> <family-id>\n");
    return 2;
  }
  char** args = argv + (self ? 2 : 1);
  Bytes uf2;
  Bytes image;
  if (!read_file(args[0], uf2) || !read_file(args[1], image)) {
    std::fprintf(stderr, "uf2_check: cannot read %s or %s\n", args[0], args[1]);
    return 1;
  }
  const Expected expected{static_cast<std::uint32_t>(std::strtoul(args[2], nullptr, 0)),
                          static_cast<std::uint32_t>(std::strtoul(args[3], nullptr, 0)),
                          static_cast<std::uint32_t>(std::strtoul(args[4], nullptr, 0))};
  const std::string error = check(uf2, image, expected);
  if (!error.empty()) {
    std::printf("uf2_check: %s: FAIL: %s\n", args[0], error.c_str());
    return 1;
  }
  std::printf("uf2_check: %s: %zu blocks of 256 bytes, 0x%08x..0x%08zx, family 0x%08x: OK\n", args[0],
              uf2.size() / 512, static_cast<unsigned>(expected.base),
              static_cast<std::size_t>(expected.base) + uf2.size() / 2,
              static_cast<unsigned>(expected.family));
  if (self) {
    const int missed = self_test(uf2, image, expected);
    std::printf("uf2_check: self-test: %d damage(s) not detected\n", missed);
    return missed == 0 ? 0 : 1;
  }
  return 0;
}
