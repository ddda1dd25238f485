#pragma once
/// Angle wrapping, one definition for every layer.

namespace sidestep {

/// `a` [rad] wrapped into (-pi, pi]; angles already inside are returned unchanged.
double wrap_angle(double a);

}  // namespace sidestep
