#include "pdamp/plate/plate_damping.hpp"

#include <string>

#include "pdamp/core/error.hpp"

namespace pdamp {

PlateDamping plate_damping(const CaseConfig& config, const ModalBasis& basis) {
    if (config.damping.model == DampingModel::modal) {
        return PlateDamping::modal(config.damping.zeta_all);
    }
    return rayleigh_damping(config, basis);
}

RayleighDamping full_plate_damping(const CaseConfig& config, const ModalBasis& basis) {
    if (config.damping.model == DampingModel::rayleigh) {
        return rayleigh_damping(config, basis);
    }
    if (config.damping.zeta_all != 0.0) {
        throw InputError(config.location_of("damping.zeta_all"), "damping.zeta_all",
                         "the full model has no damping matrix for one modal ratio over all its "
                         "modes (damping.model = \"modal\"); it runs it only at zeta_all = 0, or "
                         "damping.model = \"rayleigh\"");
    }
    return {};
}

}  // namespace pdamp
