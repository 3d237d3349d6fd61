#include "physics/fluid_model_impl.hpp"

namespace sphst {
template class FluidModel<2>;
}  // namespace sphst
