// Model's defaults (model.h).
#include "seiche/core/model.h"

#include "seiche/core/errors.h"

namespace seiche {

void Model::save_state(StateArchive&, const std::string& prefix) const {
  throw RunError("this model (" + prefix + ") cannot be checkpointed");
}

void Model::restore_state(const StateArchive&, const std::string& prefix) {
  throw RunError("this model (" + prefix + ") cannot be restored from a checkpoint");
}

}  // namespace seiche
