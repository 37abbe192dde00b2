// StrokeCompositing: CompositeStrokes (StrokeRendering.h) with the choice of its build, for the
// tests that hold its x86-64-v3 build to the baseline one. Private to the Painterly sources and
// their tests; not installed.
#ifndef tfd_StrokeCompositing_h
#define tfd_StrokeCompositing_h

#include "StrokeRendering.h"

namespace tfd
{
namespace detail
{

/// CompositeStrokes; `baseline` runs the baseline build of the band drawing even where the
/// x86-64-v3 one could (they give the same bits).
void CompositeStrokes(const std::vector<BrushStroke>& strokes, std::size_t first,
  std::size_t last, StrokeCanvas& canvas, const StrokeRenderOptions& options, bool baseline);

} // namespace detail
} // namespace tfd

#endif
