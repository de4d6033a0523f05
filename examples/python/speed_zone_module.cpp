// A C++ user primitive made available in Python: the SpeedZone type and its selection rule of
// examples/speed_zone/, registered through the open-primitive interface, handed to mpcbuilder as
// an Extension (python/mpcbuilder/extension.hpp). Python then uses it as a built-in type:
//
//   import mpcbuilder as mb, speed_zone_primitives as sz
//   builder = mb.MpcBuilder(extensions=[sz.extension])      # "SpeedZone" is in its pool
//   mb.run(scenario_file="examples/speed_zone/school_zone.yaml", extensions=[sz.extension])
#include <pybind11/pybind11.h>

#include "mpcbuilder/extension.hpp"
#include "speed_zone.hpp"

PYBIND11_MODULE(speed_zone_primitives, m) {
  m.doc() = "The SpeedZone primitive and rule of examples/speed_zone/, for mpcbuilder.";
  pybind11::module_::import("mpcbuilder");  // registers the Extension type this module returns
  m.attr("extension") = mpcb::python::Extension{
      "SpeedZone", [](mpcb::builder::MpcBuilder& builder) { speed_zone::register_speed_zone(builder); }};
  m.attr("scenario_file") = MPCB_SPEED_ZONE_SCENARIO;
}
