#include "kernels/kernel_type.hpp"

#include <stdexcept>

namespace sphst {

std::string_view kernel_name(KernelType type) {
  switch (type) {
    case KernelType::cubic: return "cubic";
    case KernelType::quintic: return "quintic";
    case KernelType::wendland_c2: return "wendland_c2";
    case KernelType::wendland_c4: return "wendland_c4";
    case KernelType::gaussian: return "gaussian";
  }
  throw std::logic_error("kernel_name: invalid KernelType");
}

KernelType parse_kernel_type(std::string_view name) {
  for (KernelType type : all_kernel_types)
    if (kernel_name(type) == name) return type;
  std::string valid;
  for (KernelType type : all_kernel_types) valid += (valid.empty() ? "" : ", ") + std::string(kernel_name(type));
  throw std::invalid_argument("unknown kernel '" + std::string(name) + "' (valid: " + valid + ")");
}

double kernel_support_factor(KernelType type) {
  switch (type) {
    case KernelType::quintic:
    case KernelType::gaussian: return 3.0;
    default: return 2.0;
  }
}

}  // namespace sphst
