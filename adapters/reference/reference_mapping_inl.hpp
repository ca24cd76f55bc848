#pragma once
#include "dembench/error.hpp"
#include "rdem/error.hpp"

namespace dembench::reference {

template <class F>
auto translating_errors(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const rdem::BlowUpError& e) {
    throw BlowUpError(e.what());
  } catch (const rdem::Error& e) {
    throw EngineError(e.what());
  }
}

}  // namespace dembench::reference
