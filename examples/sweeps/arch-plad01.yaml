# ARCH-COMP Platoon PLAD01's networked variant (docs/benchmarks-external.md) over its trigger
# policy, its periodic interval and its packet timeout: the BND specifications (claim `bounds`)
# and C1 (Zeno) checked on every case.
#   platoon sweep examples/sweeps/arch-plad01.yaml --out out/arch-plad01-sweep -j 2
name: arch-plad01-sweep
base: ../benchmarks/arch-plad01.yaml
cases: 40
seed: 7
claims: [C1, bounds]
vary:
  trigger.policy: {values: [periodic, event, self, self+guard]}
  trigger.T_p: {values: [0.005, 0.01, 0.02, 0.05]}
  controller.lti.timeout: [0.01, 0.2]
