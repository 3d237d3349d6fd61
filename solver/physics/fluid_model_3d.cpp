#include "physics/fluid_model_impl.hpp"

namespace sphst {
template class FluidModel<3>;
}  // namespace sphst
