name: grid
base: cacc-string
grid: true
vary:
  controller.cacc.k_p: {values: [0.1, 0.2]}
  trigger.policy: {values: [periodic, event]}
mode: metrics
