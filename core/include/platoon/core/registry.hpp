#pragma once
// A registry of named implementations of one interface (docs/extending.md): trigger policies
// (core), claims (proofs_numeric), integrators (rt_executor). Entries are added once, before
// use — the built-ins when the registry is first asked for, a user's own through a static
// registrar in their file — and never removed, so a pointer to an entry stays valid for the
// whole program. The schema, the CLI and its help, the executor and the benchmarks all list
// and look up entries here, so none of them names an implementation.
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "platoon/core/error.hpp"
#include "platoon/core/names.hpp"

namespace platoon::core {

// T has `std::string_view name() const`.
template <class T>
class Registry {
 public:
  explicit Registry(std::string what) : what_(std::move(what)) {}
  // With the built-ins added by `builtins(*this)`, for a function-local static that is filled
  // on first use (also when that use is another file's static registrar).
  template <class AddBuiltins>
  Registry(std::string what, AddBuiltins builtins) : what_(std::move(what)) {
    builtins(*this);
  }
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // @throws std::logic_error when the name is taken or empty: two implementations under one
  // name would make scenarios ambiguous.
  const T& add(std::unique_ptr<T> entry) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::string_view n = entry->name();
    if (n.empty()) throw std::logic_error(what_ + " registered with an empty name");
    for (const auto& e : entries_)
      if (e->name() == n)
        throw std::logic_error(what_ + " '" + std::string(n) + "' registered twice");
    entries_.push_back(std::move(entry));
    return *entries_.back();
  }

  const T* find(std::string_view name) const noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& e : entries_)
      if (e->name() == name) return e.get();
    return nullptr;
  }

  // @throws InputError naming `field`, the known names and the closest one.
  const T& get(std::string_view name, const std::string& field) const {
    if (const T* e = find(name)) return *e;
    throw InputError(field, one_of_message(name, names()));
  }

  // In registration order (built-ins first).
  std::vector<const T*> all() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<const T*> out;
    for (const auto& e : entries_) out.push_back(e.get());
    return out;
  }
  std::vector<std::string_view> names() const {
    std::vector<std::string_view> out;
    for (const T* e : all()) out.push_back(e->name());
    return out;
  }

 private:
  std::string what_;
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<T>> entries_;
};

}  // namespace platoon::core
