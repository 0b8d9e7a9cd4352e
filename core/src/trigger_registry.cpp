#include "platoon/core/trigger_policy.hpp"
#include "trigger_policies/builtin.hpp"

namespace platoon::core {

namespace {
struct WithBuiltins {
  Registry<TriggerPolicy> registry{"trigger policy"};
  WithBuiltins() {
#define PLATOON_ADD_TRIGGER_POLICY(n) registry.add(make_##n##_trigger_policy());
    PLATOON_BUILTIN_TRIGGER_POLICIES(PLATOON_ADD_TRIGGER_POLICY)
#undef PLATOON_ADD_TRIGGER_POLICY
  }
};
}  // namespace

Registry<TriggerPolicy>& trigger_policies() {
  static WithBuiltins r;  // first use, also from another file's static registrar
  return r.registry;
}

}  // namespace platoon::core
