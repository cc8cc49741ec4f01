// The units files declare: see units.hpp.

#include "mesh/units.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "mesh/common.hpp"

namespace grasp::mesh_detail {
namespace {

/// Metres per unit for the unit names of the 3MF specification.
std::optional<double> threemf_unit_metres(const std::string& unit) {
  if (unit == "micron") return 1e-6;
  if (unit == "millimeter") return 1e-3;
  if (unit == "centimeter") return 1e-2;
  if (unit == "inch") return 0.0254;
  if (unit == "foot") return 0.3048;
  if (unit == "meter") return 1.0;
  return std::nullopt;
}

bool same_scale(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(a, b); }

/// The command-line options for `metres` per file unit.
std::string unit_hint(double metres) {
  if (same_scale(metres, 1e-3)) return "--units mm (--scale 0.001)";
  if (same_scale(metres, 1e-2)) return "--units cm (--scale 0.01)";
  if (same_scale(metres, 0.0254)) return "--units in (--scale 0.0254)";
  if (same_scale(metres, 1.0)) return "--units m (--scale 1)";
  return "--scale " + fmt_double(metres);
}

/// The warning for a COLLADA unit other than `scale`; nullopt if it is `scale`.
std::optional<std::string> collada_unit_warning(const ColladaUnit& unit, double scale) {
  if (same_scale(unit.metres, scale)) return std::nullopt;
  return "the COLLADA file declares its unit as '" + unit.name + "' (" + fmt_double(unit.metres) +
         " m); coordinates are read as file units times " + fmt_double(scale) +
         " m: if the unit is right, pass " + unit_hint(unit.metres);
}

/// The warning for a COLLADA archive, whose unit assimp applies.
std::string zae_unit_warning(double scale) {
  return "the unit inside a COLLADA archive (.zae) is not read here, and "
         "assimp applies it: coordinates are metres times " +
         fmt_double(scale) + " if the file declares its unit";
}

/// The warning for a 3MF unit (nullopt: not read) other than `scale`; nullopt
/// if it is `scale`.
std::optional<std::string> threemf_unit_warning(const std::optional<std::string>& unit,
                                                double scale) {
  const std::optional<double> metres = unit ? threemf_unit_metres(*unit) : std::nullopt;
  if (!metres) {
    if (!same_scale(scale, 1.0)) return std::nullopt;
    return "cannot tell the 3MF file's unit (3MF's default is the "
           "millimetre); coordinates are read as metres: for a file in "
           "millimetres pass --units mm (--scale 0.001)";
  }
  if (same_scale(*metres, scale)) return std::nullopt;
  return "the 3MF file's unit is '" + *unit + "' (" + fmt_double(*metres) +
         " m); coordinates are read as file units times " + fmt_double(scale) +
         " m: if the unit is right, pass " + unit_hint(*metres);
}

}  // namespace

double check_declared_unit(const std::string& path, const Precheck& pre, bool collada, double scale,
                           LoadReport* rep) {
  std::optional<std::string> warning;
  double undo = 1.0;
  if (collada && rep->format == "zae") {
    warning = zae_unit_warning(scale);
  } else if (collada) {
    const ColladaUnit unit = pre.collada ? *pre.collada : read_collada_unit(path);
    undo = unit.metres;
    warning = collada_unit_warning(unit, scale);
  } else if (rep->format == "3mf") {
    warning = threemf_unit_warning(pre.threemf_unit, scale);
  }
  if (warning) rep->warnings.push_back(*warning);
  return undo;
}

}  // namespace grasp::mesh_detail
