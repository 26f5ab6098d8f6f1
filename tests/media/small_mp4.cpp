#include "small_mp4.hpp"

namespace toptrace::media::testing {

Mp4Options small_mp4_options(int fps, const std::string& title) {
  Mp4Options o;
  o.width = kSmallWidth;
  o.height = kSmallHeight;
  o.fps = {fps, 1};
  o.title = title;
  return o;
}

}  // namespace toptrace::media::testing
