// uf2_pack: converts a flat binary image into a UF2 file (format:
// github.com/microsoft/uf2), 256-byte payloads, family ID present.
//   uf2_pack <image.bin> <base-address> <family-id> <out.uf2>
// Numbers may be decimal or 0x-prefixed hex. A host tool of the build.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace {

constexpr std::uint32_t kMagicStart0 = 0x0A324655;
constexpr std::uint32_t kMagicStart1 = 0x9E5D5157;
constexpr std::uint32_t kMagicEnd = 0x0AB16F30;
constexpr std::uint32_t kFlagFamilyIdPresent = 0x00002000;
constexpr std::size_t kBlockBytes = 512;
constexpr std::size_t kPayloadBytes = 256;
constexpr std::size_t kDataOffset = 32;

void put_u32(std::vector<std::uint8_t>& block, std::size_t offset, std::uint32_t value) {
  for (std::size_t i = 0; i < 4; ++i) {
    block[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: uf2_pack <image.bin> <base-address> <family-id> <out.uf2>\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::vector<std::uint8_t> image((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    std::fprintf(stderr, "uf2_pack: cannot read %s\n", argv[1]);
    return 1;
  }
  const auto base = static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 0));
  const auto family = static_cast<std::uint32_t>(std::strtoul(argv[3], nullptr, 0));
  const std::size_t blocks = (image.size() + kPayloadBytes - 1) / kPayloadBytes;
  if (blocks == 0) {
    std::fprintf(stderr, "uf2_pack: %s is empty\n", argv[1]);
    return 1;
  }

  std::ofstream out(argv[4], std::ios::binary | std::ios::trunc);
  for (std::size_t n = 0; n < blocks; ++n) {
    std::vector<std::uint8_t> block(kBlockBytes, 0);
    put_u32(block, 0, kMagicStart0);
    put_u32(block, 4, kMagicStart1);
    put_u32(block, 8, kFlagFamilyIdPresent);
    put_u32(block, 12, base + static_cast<std::uint32_t>(n * kPayloadBytes));
    put_u32(block, 16, static_cast<std::uint32_t>(kPayloadBytes));
    put_u32(block, 20, static_cast<std::uint32_t>(n));
    put_u32(block, 24, static_cast<std::uint32_t>(blocks));
    put_u32(block, 28, family);
    for (std::size_t i = 0; i < kPayloadBytes && n * kPayloadBytes + i < image.size(); ++i) {
      block[kDataOffset + i] = image[n * kPayloadBytes + i];
    }
    put_u32(block, kBlockBytes - 4, kMagicEnd);
    out.write(reinterpret_cast<const char*>(block.data()), static_cast<std::streamsize>(block.size()));
  }
  if (!out) {
    std::fprintf(stderr, "uf2_pack: cannot write %s\n", argv[4]);
    return 1;
  }
  std::printf("uf2_pack: %s: %zu blocks at 0x%08x, family 0x%08x\n", argv[4], blocks,
              static_cast<unsigned>(base), static_cast<unsigned>(family));
  return 0;
}
