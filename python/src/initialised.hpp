#pragma once
// A bound type refuses an instance its constructor never ran. `T.__new__(T)` (or
// pybind11_object.__new__) makes one without running any C++ constructor, and pybind11 then
// hands the methods freshly allocated, unconstructed memory (type_caster_generic::load_value
// allocates it lazily): a Scenario read from it crashed or raised MemoryError. The caster of
// each bound type checks the holder first and raises TypeError.
#include <pybind11/pybind11.h>

#include <string>
#include <typeinfo>

namespace platoon::python {

template <class T>
struct initialised_caster : pybind11::detail::type_caster_base<T> {
  bool load(pybind11::handle src, bool convert) {
    if (const auto* tinfo = pybind11::detail::get_type_info(typeid(T));
        tinfo != nullptr && src && PyObject_TypeCheck(src.ptr(), tinfo->type)) {
      auto* inst = reinterpret_cast<pybind11::detail::instance*>(src.ptr());
      if (!inst->get_value_and_holder(tinfo).holder_constructed())
        throw pybind11::type_error(std::string("an uninitialised ") + tinfo->type->tp_name +
                                   " (made by __new__ without a constructor): create one with "
                                   "the functions of the platoon package");
    }
    return pybind11::detail::type_caster_base<T>::load(src, convert);
  }
};

}  // namespace platoon::python

// Every bound type: PLATOON_PYTHON_INITIALISED(platoon::core::Scenario);
#define PLATOON_PYTHON_INITIALISED(T) \
  template <>                         \
  struct pybind11::detail::type_caster<T> : ::platoon::python::initialised_caster<T> {}
