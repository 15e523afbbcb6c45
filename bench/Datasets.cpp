#include "Datasets.hpp"

#include "support/SyntheticModel.hpp"

#include <map>
#include <memory>

namespace strata::bench {

const VoxelVolume& dataset(char name, VoxelOrder order) {
    static std::map<std::pair<char, VoxelOrder>, std::unique_ptr<VoxelVolume>> cache;
    auto& slot = cache[{name, order}];
    if (!slot) {
        auto spec = test::thesisDataset(name);
        spec.order = order;
        slot = std::make_unique<VoxelVolume>(test::makeLayeredVolume(spec));
    }
    return *slot;
}

} // namespace strata::bench
