#pragma once
// Colours as straight (not premultiplied) linear RGBA in [0, 1].
#include <cstdint>
#include <glm/vec4.hpp>

namespace toptrace {

using Color = glm::vec4;

// 0xRRGGBB as a Color with the given alpha.
constexpr Color rgb(std::uint32_t hex, float alpha = 1.0f) {
  return Color(static_cast<float>((hex >> 16) & 0xffu) / 255.0f,
               static_cast<float>((hex >> 8) & 0xffu) / 255.0f,
               static_cast<float>(hex & 0xffu) / 255.0f, alpha);
}

}  // namespace toptrace
