#pragma once
/// The altimeter datum of one aircraft: the elevation whose pressure altitude is taken as its
/// height, so that the wheels on the runway sit at the runway's elevation when the geometric
/// height of the flown pressure altitude is computed (atmosphere::geometric_height_m).
///
/// [PROPOSED] (no seed section: the seed flies pressure altitude only). A departure keeps its
/// runway as the datum; an ILS clearance moves it to the landing runway. The move is not a step:
/// the datum is blended linearly in height from its value at the clearance (at the clearance
/// height) to the new runway's elevation (at that elevation), so on a non-standard day the
/// geometric height changes continuously, by at most a few per cent of the descent, and is
/// exact on the runway. Climbing above the clearance height goes back to the old datum.
namespace tgf {

class AltimeterDatum {
 public:
  /// The datum is `elevation_m` at every height (created on a runway; sea level by default).
  void set(double elevation_m) { from_m_ = to_m_ = elevation_m; }
  /// Move to `elevation_m`, starting from the present datum at the present height h_m.
  void change_to(double elevation_m, double h_m) {
    from_m_ = at(h_m);
    to_m_ = elevation_m;
    start_h_m_ = h_m;
  }
  /// The datum for the pressure altitude h_m [m].
  double at(double h_m) const {
    if (from_m_ == to_m_) return to_m_;
    const double span = start_h_m_ - to_m_;
    if (!(span > 0.0) || h_m <= to_m_) return to_m_;
    if (h_m >= start_h_m_) return from_m_;
    return to_m_ + (from_m_ - to_m_) * (h_m - to_m_) / span;
  }
  /// The elevation the datum is moving to (or is).
  double target_m() const { return to_m_; }

 private:
  double from_m_ = 0.0, to_m_ = 0.0, start_h_m_ = 0.0;
};

}  // namespace tgf
