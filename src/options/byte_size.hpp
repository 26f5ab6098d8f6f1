#pragma once
// Sizes of memory as people write them: "512M", "4G", "1.5G", "800000000" (bytes). K, M, G and
// T are powers of 1024, as in Slurm's --mem and ulimit; a trailing "B" or "iB" is allowed.
#include <cstdint>
#include <string>
#include <string_view>

namespace toptrace::options {

// Bytes; InputError "<flag>: found "...", expected a size such as 512M or 4G" otherwise.
std::uint64_t parse_byte_size(std::string_view text, std::string_view flag);

// For messages: "870 MiB", "3.4 GiB", "12 KiB", "100 bytes".
std::string format_bytes(std::uint64_t bytes);

}  // namespace toptrace::options
