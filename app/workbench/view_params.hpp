#pragma once
// The parameters a viewer draws a frame with: those the frame was computed with
// (FrameResult::parameters), so that on a frame kept with earlier parameters the drawn
// thresholds (the alpha line, the friction cone, the jaw width) agree with its regions and
// grasps. The current parameters only when there is no frame or it carries none.
#include "common/parameters.hpp"
#include "engine_worker.hpp"

namespace gw::app {

/// P of frame `f`'s parameter set, else P::fromParameters(current).
template <class P>
P viewParams(const FramePtr& f, const ParameterSet& current) {
  return f && f->parameters ? P::fromParameters(*f->parameters) : P::fromParameters(current);
}

}  // namespace gw::app
