#pragma once
// for_each_array(fn) calls fn(name, array) for every per-particle array of a structure of
// arrays (particles, rates, interface fields), const or not. The structure lists its arrays
// once, in a static visit_arrays(self, fn), so a reorder or a checkpoint can never forget one.
namespace sphst {

template <class Derived>
struct NamedArrays {
  template <class Fn>
  void for_each_array(Fn&& fn) { Derived::visit_arrays(static_cast<Derived&>(*this), fn); }
  template <class Fn>
  void for_each_array(Fn&& fn) const { Derived::visit_arrays(static_cast<const Derived&>(*this), fn); }
};

}  // namespace sphst
