#pragma once
// Conservative advancement along a motion parametrised by t in [0, end], from both ends in turn:
// the motion is free when, at every probe, margin(t) (a lower bound of the clearance there) is
// at least `contact`, and the probes' reaches cover [0, end]. reach(m) is how far along t a
// clearance of m lets the march step before anything could be touched. A blocked motion is
// usually blocked near one end, which a march from the other alone approaches in ever shorter
// steps; from both ends, that end's first probe finds it.
#include <concepts>

namespace bowc {

template <class Margin, class Reach>
  requires std::invocable<Margin, double> && std::invocable<Reach, double>
bool advance_from_both_ends(double end, double contact, Margin margin, Reach reach) {
  for (double lo = 0.0, hi = end;;) {
    const double from_a = margin(lo);
    if (!(from_a >= contact)) return false;  // (NaN: the world cannot say, so not free)
    if ((lo += reach(from_a)) >= hi) return true;
    const double from_b = margin(hi);
    if (!(from_b >= contact)) return false;
    if ((hi -= reach(from_b)) <= lo) return true;
  }
}

}  // namespace bowc
