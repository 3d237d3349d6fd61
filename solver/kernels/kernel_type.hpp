#pragma once
// The kernels a scene can name ([discretization] kernel), and their support in units of h.
#include <array>
#include <string>
#include <string_view>

namespace sphst {

enum class KernelType { cubic, quintic, wendland_c2, wendland_c4, gaussian };

inline constexpr std::array<KernelType, 5> all_kernel_types{
    KernelType::cubic, KernelType::quintic, KernelType::wendland_c2, KernelType::wendland_c4,
    KernelType::gaussian};

// Scene-file name of a kernel: "cubic", "quintic", "wendland_c2", "wendland_c4", "gaussian".
std::string_view kernel_name(KernelType type);

// Parses a scene-file kernel name; throws std::invalid_argument naming the valid ones.
KernelType parse_kernel_type(std::string_view name);

// Support radius divided by h (2 for cubic and Wendland, 3 for quintic and Gaussian).
double kernel_support_factor(KernelType type);

}  // namespace sphst
