#pragma once
// How a frame's exposure turns the body's sectors (the camera's shutter, [animation].shutter).
// The cone's body-fixed sectors repeat every `period` sectors; a frame averages them over the
// angle the body turns about its drawn axis during the exposure. A camera with a 180° shutter
// still strobes a spin that turns more than half a period between frames (the wagon-wheel
// effect: the faint pattern left after the average seems to turn slowly, or backwards). Such a
// spin cannot be shown at this frame rate at all, so it is averaged over whole periods: the
// sectors become their mean colour, the smooth blur the eye sees of a fast top. At half a period
// per frame (the frame rate's Nyquist limit) the direction of the turn is lost; from a third on
// (fewer than three frames per period) the pattern is seen to jump. Between the two the sweep
// grows smoothly to the whole period, so a spin that slows through them sharpens without a
// jump.
#include <cstddef>

#include "options/animation_options.hpp"

namespace toptrace::viz {

// The exposure of one frame and the interval between frames, in simulated seconds.
struct Exposure {
  double seconds = 0;           // shutter/360 · speed/fps; 0: an instant
  double frame_interval_s = 0;  // speed/fps
};
Exposure exposure_of(const options::AnimationOptions& a);

// The sectors' pattern repeats every this many sectors: the palette's length when it divides
// the sector count, else the whole turn.
int sector_period(int sectors, std::size_t colours);

// Per-frame turns (in pattern periods) where the shown sweep starts growing to a whole period,
// and where it has reached one.
inline constexpr double kStrobeStart = 0.3, kStrobeFull = 0.5;

// The angle the sectors are averaged over, rad, for a spin of `spin_rad_s` about the drawn axis
// with `period_rad` the pattern's period: the exposure's sweep |spin| · exposure, or (as above)
// the whole number of periods at or above it once the frame-to-frame turn would strobe.
double shown_sweep_rad(double spin_rad_s, const Exposure& exposure, double period_rad);

}  // namespace toptrace::viz
