#include "platoon/core/trigger_policy.hpp"
#include "trigger_policies/builtin.hpp"

namespace platoon::core {

Registry<TriggerPolicy>& trigger_policies() {
#define PLATOON_ADD_TRIGGER_POLICY(n) r.add(make_##n##_trigger_policy());
  static Registry<TriggerPolicy> registry("trigger policy", [](Registry<TriggerPolicy>& r) {
    PLATOON_BUILTIN_TRIGGER_POLICIES(PLATOON_ADD_TRIGGER_POLICY)
  });
#undef PLATOON_ADD_TRIGGER_POLICY
  return registry;
}

}  // namespace platoon::core
