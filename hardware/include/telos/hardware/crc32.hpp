#pragma once

#include <cstdint>
#include <span>

namespace telos::hardware {

/// CRC-32 as used by Ethernet, zlib and PNG (reflected polynomial 0xEDB88320, initial value and
/// final xor 0xFFFFFFFF). `crc32("123456789") == 0xCBF43926`.
[[nodiscard]] std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace telos::hardware
