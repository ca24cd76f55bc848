#pragma once
// The Python driver (yade_driver.py) embedded at build time, so that a built
// dembench never depends on the source tree to run YADE.

namespace dembench::yade {

[[nodiscard]] const char* driver_source();

}  // namespace dembench::yade
