# Every number README.md and docs/*.md quote from a command, the command, and the digits the docs
# give: scripts/check_docs.py reruns them (docs/verification.md "Docs whose numbers are rerun").
# Fields: id; doc; quote (verbatim, whitespace-insensitive); expect (the digits, part of the
# quote); run (a shell command: {platoon} the binary, {repo} the checkout, {out} a scratch folder,
# also the cwd); read (stdout, stderr or a file in {out}) and match (a regex, one group, every
# match taken), or json ("FILE:dotted.path", '*' for every element); reduce (first, last, min,
# max, mean, sum, count); offset (added first), scale; round (digits; -2: hundreds); format
# (Python's; "," for 8,000; "·10" for 3·10⁻⁴); exit (allowed exit codes, default [0, 3]); fast
# (in the ctest check_docs_fast: commands of a few seconds). Braces in run are written {{ }}.
numbers:

# ---- README.md, "What the checks found" ---------------------------------------------------------
- id: readme-c1-min-interval
  doc: README.md
  quote: "the minimum inter-event time is ~7 µs"
  expect: "7"
  run: "{platoon} verify linear --json {out}/v.json"
  match: 'C1\s+AV\d+\s+min inter-event time \[s\]\s+\S+\s+(\S+)'
  reduce: min
  scale: 1e6
  format: ".0f"
  fast: true
- id: readme-c2-ratio-max
  doc: README.md
  quote: "reaches up to 20× the threshold"
  expect: "20"
  run: "{platoon} verify linear-queue --json {out}/v.json"
  match: 'C2\s+AV\d+\s+max hold-error ratio rho\s+\S+\s+(\S+)'
  reduce: max
  format: ".0f"
  fast: true
- id: readme-c2-share-min
  doc: README.md
  quote: "at 25–28 % of sample instants"
  expect: "25"
  run: "{platoon} verify linear --json {out}/v.json"
  match: 'C2 AV\d+: ([0-9.]+)% of sample instants have rho > 1'
  reduce: min
  format: ".0f"
  fast: true
- id: readme-c2-share-max
  doc: README.md
  quote: "at 25–28 % of sample instants"
  expect: "28"
  run: "{platoon} verify linear --json {out}/v.json"
  match: 'C2 AV\d+: ([0-9.]+)% of sample instants have rho > 1'
  reduce: max
  format: ".0f"
  fast: true
- id: readme-c3-uub
  doc: README.md
  quote: "spacing errors ≤ 0.17 m"
  expect: "0.17"
  run: "{platoon} verify linear --json {out}/v.json"
  match: 'C3\s+AV\d+\s+ultimate \|longitudinal error\| \[m\]\s+\S+\s+(\S+)'
  reduce: max
  format: ".2f"
  fast: true
- id: readme-table1-av1
  doc: README.md
  quote: "AV1 triggers 33.7 % (paper 36.4 %)"
  expect: "33.7"
  run: "{platoon} run linear --out {out}/r"
  match: '(?m)^  AV1\s+\d+\s+\d+\s+([0-9.]+)\s+[0-9.]+$'
  format: ".1f"
  fast: true
- id: readme-table1-followers
  doc: README.md
  quote: "the followers trigger 33 %, not the paper's 89 %"
  expect: "33"
  run: "{platoon} run linear --out {out}/r"
  match: '(?m)^  AV[234]\s+\d+\s+\d+\s+([0-9.]+)\s+[0-9.]+$'
  reduce: mean
  format: ".0f"
  fast: true
- id: readme-predecessor-observer-collision
  doc: README.md
  quote: "it drives the followers into each other within 0.34 s"
  expect: "0.34"
  run: "{platoon} run linear --set observer.innovation=predecessor --out {out}/r"
  match: 'min pairwise distance [0-9.]+ m \(AV\d+-AV\d+ at t = ([0-9.]+) s\)'
  format: ".2f"
  fast: true
- id: readme-c7-growth-av1
  doc: README.md
  quote: "(133 → 181 mm over `scenarios/linear-8.yaml` with the leader's braking as the only excitation)"
  expect: "133"
  run: "{platoon} verify {repo}/scenarios/linear-8.yaml --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json {out}/v.json"
  match: 'max \|e\| AV1 ([0-9.]+) m'
  scale: 1000
  format: ".0f"
- id: readme-c7-growth-av8
  doc: README.md
  quote: "(133 → 181 mm over `scenarios/linear-8.yaml` with the leader's braking as the only excitation)"
  expect: "181"
  run: "{platoon} verify {repo}/scenarios/linear-8.yaml --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json {out}/v.json"
  match: ', AV8 ([0-9.]+) m at t'
  scale: 1000
  format: ".0f"
- id: readme-c7-growth-per-vehicle-min
  doc: README.md
  quote: "spacing errors grow 1–6 % per vehicle"
  expect: "1"
  note: the peak gains of the pairs after the first (AV1's error is to the reference)
  run: "{platoon} verify {repo}/scenarios/linear-8.yaml --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json {out}/v.json"
  match: 'C7\s+AV[3-8]\s+peak gain \S+ / \S+\s+\S+\s+(\S+)'
  reduce: min
  offset: -1
  scale: 100
  format: ".0f"
- id: readme-c7-growth-per-vehicle-max
  doc: README.md
  quote: "spacing errors grow 1–6 % per vehicle"
  expect: "6"
  run: "{platoon} verify {repo}/scenarios/linear-8.yaml --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json {out}/v.json"
  match: 'C7\s+AV[3-8]\s+peak gain \S+ / \S+\s+\S+\s+(\S+)'
  reduce: max
  offset: -1
  scale: 100
  format: ".0f"
- id: readme-c7-frequency-paper
  doc: README.md
  quote: "its gain reaches 1.12 at 2 rad/s"
  expect: "1.12"
  run: "{platoon} verify {repo}/scenarios/linear-8.yaml --frequency-sweep --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json {out}/v.json"
  match: 'max \|Gamma\(j2\)\| measured\s+\S+\s+(\S+)'
  format: ".2f"
- id: readme-cacc-closed-form-agreement
  doc: README.md
  quote: "closed-form Γ(jω) of the implemented loop to 3·10⁻⁴ under `periodic`"
  expect: "3·10⁻⁴"
  run: "{platoon} verify cacc-string --policy periodic --frequency-sweep --json {out}/v.json"
  match: '\|measured - closed form\| / closed at w = \S+\s+\S+\s+(\S+)'
  reduce: max
  format: "·10"
  fast: true
- id: readme-cacc-threshold
  doc: README.md
  quote: "the CACC is string stable for h ≥ 0.273 s"
  expect: "0.273"
  run: "{platoon} verify cacc-string --policy periodic --frequency-sweep --json {out}/v.json"
  match: 'smallest string-stable h: cacc ([0-9.]+) s'
  format: ".3f"
  fast: true
- id: readme-acc-threshold
  doc: README.md
  quote: "the ACC only for h ≥ 3.16 s"
  expect: "3.16"
  run: "{platoon} verify cacc-string --policy periodic --frequency-sweep --json {out}/v.json"
  match: 'smallest string-stable h: cacc [0-9.]+ s, acc ([0-9.]+) s'
  format: ".2f"
  fast: true
- id: readme-cacc-event-low-frequency
  doc: README.md
  quote: "(measured gains up to 1.039 at 0.5 rad/s and 1.793 at 5 rad/s)"
  expect: "1.039"
  run: "{platoon} verify cacc-string --policy event --frequency-sweep --json {out}/v.json"
  match: 'max \|Gamma\(j0.5\)\| measured\s+\S+\s+(\S+)'
  format: ".3f"
  fast: true
- id: readme-cacc-event-high-frequency
  doc: README.md
  quote: "(measured gains up to 1.039 at 0.5 rad/s and 1.793 at 5 rad/s)"
  expect: "1.793"
  run: "{platoon} verify cacc-string --policy event --frequency-sweep --json {out}/v.json"
  match: 'max \|Gamma\(j5\)\| measured\s+\S+\s+(\S+)'
  format: ".3f"
  fast: true
- id: readme-cacc-self-packets
  doc: README.md
  quote: "a quarter of `periodic`'s packets (2.40 % of the samples against 10.00 %)"
  expect: "2.40"
  run: "{platoon} run cacc-string --set trigger.policy=self --out {out}/r"
  match: '(?m)^  AV\d+\s+\d+\s+\d+\s+([0-9.]+)\s+[0-9.]+$'
  reduce: mean
  format: ".2f"
  fast: true
- id: readme-cacc-periodic-packets
  doc: README.md
  quote: "a quarter of `periodic`'s packets (2.40 % of the samples against 10.00 %)"
  expect: "10.00"
  run: "{platoon} run cacc-string --set trigger.policy=periodic --out {out}/r"
  match: '(?m)^  AV\d+\s+\d+\s+\d+\s+([0-9.]+)\s+[0-9.]+$'
  reduce: mean
  format: ".2f"
  fast: true
- id: readme-first-command-jerk
  doc: README.md
  quote: "the controller's first command has a jerk of ~8,800 m/s³"
  expect: "8,800"
  run: "{platoon} verify linear --json {out}/v.json"
  match: 'C1 AV1: .*\(max \|udot\| = ([0-9.]+)\)'
  round: -2
  format: ","
  fast: true

# ---- docs/benchmarks-external.md ------------------------------------------------------------
- id: arch-plad01-periodic-triggers
  doc: docs/benchmarks-external.md
  quote: "| `periodic` (T_p = 10 ms) | 8,000 | −10.54 | −3.429 | −3.534 | 19.46 |"
  expect: "8,000"
  run: "{platoon} run {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=periodic --out {out}/r"
  match: '(?m)^  AV\d+\s+(\d+)\s+\d+\s+[0-9.]+\s+[0-9.]+$'
  reduce: sum
  format: ","
  fast: true
- id: arch-plad01-periodic-min-e1
  doc: docs/benchmarks-external.md
  quote: "| `periodic` (T_p = 10 ms) | 8,000 | −10.54 | −3.429 | −3.534 | 19.46 |"
  expect: "−10.54"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/v.json"
  match: 'BND50-e1: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-periodic-min-e2
  doc: docs/benchmarks-external.md
  quote: "| `periodic` (T_p = 10 ms) | 8,000 | −10.54 | −3.429 | −3.534 | 19.46 |"
  expect: "−3.429"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/v.json"
  match: 'BND50-e2: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".3f"
  fast: true
- id: arch-plad01-periodic-min-e3
  doc: docs/benchmarks-external.md
  quote: "| `periodic` (T_p = 10 ms) | 8,000 | −10.54 | −3.429 | −3.534 | 19.46 |"
  expect: "−3.534"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/v.json"
  match: 'BND50-e3: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".3f"
  fast: true
- id: arch-plad01-periodic-bnd30-margin
  doc: docs/benchmarks-external.md
  quote: "| `periodic` (T_p = 10 ms) | 8,000 | −10.54 | −3.429 | −3.534 | 19.46 |"
  expect: "19.46"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/v.json"
  match: 'BND30-e\d: min spacing_error\(AV\d\)\s+\S+\s+\S+\s+\S+\s+(\S+)'
  reduce: min
  format: ".2f"
  fast: true
- id: arch-plad01-continuous-triggers
  doc: docs/benchmarks-external.md
  quote: "| `continuous` (the benchmark; timeout 0) | 0 | −10.54 | −3.426 | −3.546 | 19.46 |"
  expect: "0"
  run: "{platoon} run {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 -q --out {out}/r"
  json: "r/summary.json:vehicles.*.triggers"
  reduce: sum
  fast: true
- id: arch-plad01-continuous-min-e1
  doc: docs/benchmarks-external.md
  quote: "| `continuous` (the benchmark; timeout 0) | 0 | −10.54 | −3.426 | −3.546 | 19.46 |"
  expect: "−10.54"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --json {out}/v.json"
  match: 'BND50-e1: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-continuous-min-e2
  doc: docs/benchmarks-external.md
  quote: "| `continuous` (the benchmark; timeout 0) | 0 | −10.54 | −3.426 | −3.546 | 19.46 |"
  expect: "−3.426"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --json {out}/v.json"
  match: 'BND50-e2: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".3f"
  fast: true
- id: arch-plad01-continuous-min-e3
  doc: docs/benchmarks-external.md
  quote: "| `continuous` (the benchmark; timeout 0) | 0 | −10.54 | −3.426 | −3.546 | 19.46 |"
  expect: "−3.546"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --json {out}/v.json"
  match: 'BND50-e3: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".3f"
  fast: true
- id: arch-plad01-continuous-bnd30-margin
  doc: docs/benchmarks-external.md
  quote: "| `continuous` (the benchmark; timeout 0) | 0 | −10.54 | −3.426 | −3.546 | 19.46 |"
  expect: "19.46"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --json {out}/v.json"
  match: 'BND30-e\d: min spacing_error\(AV\d\)\s+\S+\s+\S+\s+\S+\s+(\S+)'
  reduce: min
  format: ".2f"
  fast: true
- id: arch-plad01-event-triggers
  doc: docs/benchmarks-external.md
  quote: "| `event` | 365 | −10.34 | −15.76 | −16.36 | 13.64 |"
  expect: "365"
  run: "{platoon} run {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=event --out {out}/r"
  match: '(?m)^  AV\d+\s+(\d+)\s+\d+\s+[0-9.]+\s+[0-9.]+$'
  reduce: sum
  format: ","
  fast: true
- id: arch-plad01-event-min-e1
  doc: docs/benchmarks-external.md
  quote: "| `event` | 365 | −10.34 | −15.76 | −16.36 | 13.64 |"
  expect: "−10.34"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy event --json {out}/v.json"
  match: 'BND50-e1: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-event-min-e2
  doc: docs/benchmarks-external.md
  quote: "| `event` | 365 | −10.34 | −15.76 | −16.36 | 13.64 |"
  expect: "−15.76"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy event --json {out}/v.json"
  match: 'BND50-e2: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-event-min-e3
  doc: docs/benchmarks-external.md
  quote: "| `event` | 365 | −10.34 | −15.76 | −16.36 | 13.64 |"
  expect: "−16.36"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy event --json {out}/v.json"
  match: 'BND50-e3: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-event-bnd30-margin
  doc: docs/benchmarks-external.md
  quote: "| `event` | 365 | −10.34 | −15.76 | −16.36 | 13.64 |"
  expect: "13.64"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy event --json {out}/v.json"
  match: 'BND30-e\d: min spacing_error\(AV\d\)\s+\S+\s+\S+\s+\S+\s+(\S+)'
  reduce: min
  format: ".2f"
  fast: true
- id: arch-plad01-self-triggers
  doc: docs/benchmarks-external.md
  quote: "| `self` | 1,674 | −10.32 | −10.82 | −9.467 | 19.18 |"
  expect: "1,674"
  run: "{platoon} run {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=self --out {out}/r"
  match: '(?m)^  AV\d+\s+(\d+)\s+\d+\s+[0-9.]+\s+[0-9.]+$'
  reduce: sum
  format: ","
  fast: true
- id: arch-plad01-self-min-e1
  doc: docs/benchmarks-external.md
  quote: "| `self` | 1,674 | −10.32 | −10.82 | −9.467 | 19.18 |"
  expect: "−10.32"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy self --json {out}/v.json"
  match: 'BND50-e1: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-self-min-e2
  doc: docs/benchmarks-external.md
  quote: "| `self` | 1,674 | −10.32 | −10.82 | −9.467 | 19.18 |"
  expect: "−10.82"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy self --json {out}/v.json"
  match: 'BND50-e2: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-self-min-e3
  doc: docs/benchmarks-external.md
  quote: "| `self` | 1,674 | −10.32 | −10.82 | −9.467 | 19.18 |"
  expect: "−9.467"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy self --json {out}/v.json"
  match: 'BND50-e3: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".3f"
  fast: true
- id: arch-plad01-self-bnd30-margin
  doc: docs/benchmarks-external.md
  quote: "| `self` | 1,674 | −10.32 | −10.82 | −9.467 | 19.18 |"
  expect: "19.18"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy self --json {out}/v.json"
  match: 'BND30-e\d: min spacing_error\(AV\d\)\s+\S+\s+\S+\s+\S+\s+(\S+)'
  reduce: min
  format: ".2f"
  fast: true
- id: arch-plad01-self-guard-triggers
  doc: docs/benchmarks-external.md
  quote: "| `self+guard` | 1,767 | −10.30 | −11.10 | −9.014 | 18.90 |"
  expect: "1,767"
  run: "{platoon} run {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=self+guard --out {out}/r"
  match: '(?m)^  AV\d+\s+(\d+)\s+\d+\s+[0-9.]+\s+[0-9.]+$'
  reduce: sum
  format: ","
  fast: true
- id: arch-plad01-self-guard-min-e1
  doc: docs/benchmarks-external.md
  quote: "| `self+guard` | 1,767 | −10.30 | −11.10 | −9.014 | 18.90 |"
  expect: "−10.30"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy self+guard --json {out}/v.json"
  match: 'BND50-e1: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-self-guard-min-e2
  doc: docs/benchmarks-external.md
  quote: "| `self+guard` | 1,767 | −10.30 | −11.10 | −9.014 | 18.90 |"
  expect: "−11.10"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy self+guard --json {out}/v.json"
  match: 'BND50-e2: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: arch-plad01-self-guard-min-e3
  doc: docs/benchmarks-external.md
  quote: "| `self+guard` | 1,767 | −10.30 | −11.10 | −9.014 | 18.90 |"
  expect: "−9.014"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy self+guard --json {out}/v.json"
  match: 'BND50-e3: min spacing_error\(AV\d\)\s+\S+\s+(\S+)'
  format: ".3f"
  fast: true
- id: arch-plad01-self-guard-bnd30-margin
  doc: docs/benchmarks-external.md
  quote: "| `self+guard` | 1,767 | −10.30 | −11.10 | −9.014 | 18.90 |"
  expect: "18.90"
  run: "{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy self+guard --json {out}/v.json"
  match: 'BND30-e\d: min spacing_error\(AV\d\)\s+\S+\s+\S+\s+\S+\s+(\S+)'
  reduce: min
  format: ".2f"
  fast: true
- id: arch-plad01-falsifier-e1
  doc: docs/benchmarks-external.md
  quote: "lowest e1: −26.8503 m at t = 13.75 s"
  expect: "−26.8503"
  run: "{platoon} falsify {repo}/examples/falsify/plad01-bnd30.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  offset: -30
  format: ".4f"
- id: arch-plad01-falsifier-time
  doc: docs/benchmarks-external.md
  quote: "lowest e1: −26.8503 m at t = 13.75 s"
  expect: "13.75"
  run: "{platoon} falsify {repo}/examples/falsify/plad01-bnd30.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.time"
  format: ".2f"
- id: arch-plan01-falsifier-e1
  doc: docs/benchmarks-external.md
  quote: "worst e1 −25.5371 m, the loss after the minimum"
  expect: "−25.5371"
  run: "{platoon} falsify {repo}/examples/falsify/plan01-bnd30.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  offset: -30
  format: ".4f"
- id: arch-plaa01-falsifier-e1
  doc: docs/benchmarks-external.md
  quote: "−27.2638 m, below PLAD01's minimum"
  expect: "−27.2638"
  run: "{platoon} falsify {repo}/examples/falsify/plaa01-bnd30.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  offset: -30
  format: ".4f"
- id: falsify-plad01-margin
  doc: docs/falsify.md
  quote: "worst e_1 = −26.8503 m at t = 13.75 s (margin 3.14973 to BND30)"
  expect: "3.14973"
  run: "{platoon} falsify {repo}/examples/falsify/plad01-bnd30.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  format: ".5f"
- id: falsify-plan01-margin
  doc: docs/falsify.md
  quote: "worst e_1 = −25.5371 m at t = 18.5 s (margin 4.46291)"
  expect: "4.46291"
  run: "{platoon} falsify {repo}/examples/falsify/plan01-bnd30.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  format: ".5f"
- id: falsify-plaa01-margin
  doc: docs/falsify.md
  quote: "worst e_1 = −27.2638 m at t = 13.51 s (margin 2.73618)"
  expect: "2.73618"
  run: "{platoon} falsify {repo}/examples/falsify/plaa01-bnd30.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  format: ".5f"
- id: tabuada-executions
  doc: docs/benchmarks-external.md
  quote: "| executions in 10 s | 218 |"
  expect: "218"
  run: "{platoon} run {repo}/examples/benchmarks/tabuada2007.yaml --out {out}/r"
  match: '(?m)^  AV\d+\s+(\d+)\s+\d+\s+[0-9.]+\s+[0-9.]+$'
  fast: true
- id: tabuada-tau
  doc: docs/benchmarks-external.md
  quote: "| τ (the theorem's bound, computed by the policy from A, B, K, σ) | 0.0284 s |"
  expect: "0.0284"
  run: "{platoon} verify {repo}/examples/benchmarks/tabuada2007.yaml --json {out}/v.json"
  match: 'C1\s+AV1\s+min inter-event time \[s\]\s+(?:pass|cert\.)\s+\S+\s+(\S+)'
  format: ".4f"
  fast: true
- id: tabuada-shortest
  doc: docs/benchmarks-external.md
  quote: "| shortest, longest interval | 0.030 s, 0.079 s |"
  expect: "0.030"
  run: "{platoon} verify {repo}/examples/benchmarks/tabuada2007.yaml --json {out}/v.json"
  match: 'C1\s+AV1\s+min inter-event time \[s\]\s+(?:pass|cert\.)\s+(\S+)'
  format: ".3f"
  fast: true
- id: tabuada-c1-margin
  doc: docs/benchmarks-external.md
  quote: "| C1: shortest interval against max(τ, T) | pass, margin 0.0016 s (ratio 1.06) |"
  expect: "0.0016"
  run: "{platoon} verify {repo}/examples/benchmarks/tabuada2007.yaml --json {out}/v.json"
  match: 'C1\s+AV1\s+min inter-event time \[s\]\s+(?:pass|cert\.)\s+\S+\s+\S+\s+(\S+)'
  format: ".4f"
  fast: true
- id: plexe-table-cacc-string-cacc-threshold
  doc: docs/benchmarks-external.md
  quote: "| `cacc-string` | 0.1 | 0.2728 s; 3.1627 s |"
  expect: "0.2728"
  run: "{platoon} verify cacc-string --frequency-sweep --json {out}/v.json"
  match: 'smallest string-stable h: cacc ([0-9.]+) s'
  format: ".4f"
  fast: true
- id: plexe-table-cacc-string-acc-threshold
  doc: docs/benchmarks-external.md
  quote: "| `cacc-string` | 0.1 | 0.2728 s; 3.1627 s |"
  expect: "3.1627"
  run: "{platoon} verify cacc-string --frequency-sweep --json {out}/v.json"
  match: 'smallest string-stable h: cacc [0-9.]+ s, acc ([0-9.]+) s'
  format: ".4f"
  fast: true
- id: plexe-table-plexe-cacc-threshold
  doc: docs/benchmarks-external.md
  quote: "| Plexe's defaults | 0.5 | 0.3008 s; 3.1628 s |"
  expect: "0.3008"
  run: "{platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/v.json"
  match: 'smallest string-stable h: cacc ([0-9.]+) s'
  format: ".4f"
  fast: true
- id: plexe-table-plexe-acc-threshold
  doc: docs/benchmarks-external.md
  quote: "| Plexe's defaults | 0.5 | 0.3008 s; 3.1628 s |"
  expect: "3.1628"
  run: "{platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/v.json"
  match: 'smallest string-stable h: cacc [0-9.]+ s, acc ([0-9.]+) s'
  format: ".4f"
  fast: true

# ---- docs/verification.md (more in the helper-written section below) ---------------------------
- id: verification-c7-event-av2-peak-time
  doc: docs/verification.md
  quote: "AV2's maximum is at t = 18.57 s, the braking starts at 25 s"
  expect: "18.57"
  run: "{platoon} verify {repo}/scenarios/linear-8.yaml --policy event --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json {out}/v.json"
  match: 'C7 AV2: max \|e\| AV1 [0-9.]+ m at t = [0-9.]+ s, AV2 [0-9.]+ m at t = ([0-9.]+) s'
  format: ".2f"
- id: verification-c7-event-av2-peak
  doc: docs/verification.md
  quote: "**`event` makes AV2 much worse** (297 mm, ℓ∞ gain 2.2 at the first pair)"
  expect: "297"
  run: "{platoon} verify {repo}/scenarios/linear-8.yaml --policy event --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json {out}/v.json"
  match: 'C7 AV2: max \|e\| AV1 [0-9.]+ m at t = [0-9.]+ s, AV2 ([0-9.]+) m'
  scale: 1000
  format: ".0f"

# ---- docs/verification.md, docs/reproduction.md, docs/robustness.md ----------------------------
- id: 'verification-summary-c1-min'
  doc: 'docs/verification.md'
  quote: 'the minimum is small: 7.3 µs (AV1, at t = 4.7 ms)'
  expect: '7.3'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C1.0.min_interval'
  scale: 1000000
  format: '.1f'
  fast: true
- id: 'verification-summary-c1-min-time'
  doc: 'docs/verification.md'
  quote: 'the minimum is small: 7.3 µs (AV1, at t = 4.7 ms)'
  expect: '4.7'
  run: '{platoon} verify linear'
  match: 'C1\s+AV1\s+min inter-event time \[s\]\s+(?:pass|cert\.)\s+\S+\s+\S+\s+\S+\s+(\S+)'
  scale: 1000
  format: '.1f'
  fast: true
- id: 'verification-c1-av2-measured'
  doc: 'docs/verification.md'
  quote: '| AV2 | 11.7 µs | 7.45 µs | 14.3 µs | pass |'
  expect: '11.7'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C1.1.min_interval'
  scale: 1000000
  format: '.1f'
  fast: true
- id: 'verification-c1-av2-tau-proof'
  doc: 'docs/verification.md'
  quote: '| AV2 | 11.7 µs | 7.45 µs | 14.3 µs | pass |'
  expect: '14.3'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C1.1.tau_proof'
  scale: 1000000
  format: '.1f'
  fast: true
- id: 'verification-c1-av3-tau-proof'
  doc: 'docs/verification.md'
  quote: '| AV3 | 12.0 µs | 7.37 µs | 42.1 µs | pass |'
  expect: '42.1'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C1.2.tau_proof'
  scale: 1000000
  format: '.1f'
  fast: true
- id: 'verification-c1-av4-tau-rule'
  doc: 'docs/verification.md'
  quote: '| AV4 | 14.7 µs | 9.89 µs | 30.0 µs | pass |'
  expect: '9.89'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C1.3.tau_rule'
  scale: 1000000
  format: '.2f'
  fast: true
- id: 'verification-c1-event-tau-proof-max'
  doc: 'docs/verification.md'
  quote: '| linear / event | all | 1.000 ms (= T) | – | 5.75–102 µs |'
  expect: '102'
  run: '{platoon} verify linear --policy event'
  json: 'out/linear/verify.json:details.C1.*.tau_proof'
  reduce: 'max'
  scale: 1000000
  format: '.0f'
  fast: true
- id: 'verification-c1-queue-av3-tau-proof'
  doc: 'docs/verification.md'
  quote: '| linear-queue / self | AV3 | 61.2 µs | 12.0 µs | 56.1 µs | pass |'
  expect: '56.1'
  run: '{platoon} verify linear-queue'
  json: 'out/linear-queue/verify.json:details.C1.2.tau_proof'
  scale: 1000000
  format: '.1f'
  fast: true
- id: 'verification-c1-av2-udot'
  doc: 'docs/verification.md'
  quote: 'slope (up to 6714 m/s³ for AV2)'
  expect: '6714'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C1.1.max_abs_udot'
  format: '.0f'
  fast: true
- id: 'verification-c1-av2-upsilon'
  doc: 'docs/verification.md'
  quote: 'the sampled estimate of sup |dū/dt| (3490)'
  expect: '3490'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C1.1.upsilon.0'
  format: '.0f'
  fast: true
- id: 'verification-c2-self-av1'
  doc: 'docs/verification.md'
  quote: '| linear / self | 17.6, 14.6, 16.4, 13.6 |'
  expect: '17.6'
  run: '{platoon} verify linear'
  match: 'C2\s+AV1\s+max hold-error ratio rho\s+\S+\s+(\S+)'
  format: '.1f'
  fast: true
- id: 'verification-c2-self-av4'
  doc: 'docs/verification.md'
  quote: '| linear / self | 17.6, 14.6, 16.4, 13.6 |'
  expect: '13.6'
  run: '{platoon} verify linear'
  match: 'C2\s+AV4\s+max hold-error ratio rho\s+\S+\s+(\S+)'
  format: '.1f'
  fast: true
- id: 'verification-c2-self-fraction-av2'
  doc: 'docs/verification.md'
  quote: '25.4 %, 27.4 %, 27.0 %, 27.8 %'
  expect: '27.4'
  run: '{platoon} verify linear'
  match: 'C2 AV2: (\S+)% of sample instants have rho > 1'
  format: '.1f'
  fast: true
- id: 'verification-c2-queue-av3'
  doc: 'docs/verification.md'
  quote: '| linear-queue / self | 17.6, 16.5, 19.9, 13.8 |'
  expect: '19.9'
  run: '{platoon} verify linear-queue'
  match: 'C2\s+AV3\s+max hold-error ratio rho\s+\S+\s+(\S+)'
  format: '.1f'
  fast: true
- id: 'verification-c2-queue-fraction-av2'
  doc: 'docs/verification.md'
  quote: '25.4 %, 27.6 %, 26.5 %, 26.7 %'
  expect: '27.6'
  run: '{platoon} verify linear-queue'
  match: 'C2 AV2: (\S+)% of sample instants have rho > 1'
  format: '.1f'
  fast: true
- id: 'verification-c2-event-max'
  doc: 'docs/verification.md'
  quote: '| linear / event | 1.000 (all) | 0 % | yes: pass |'
  expect: '1.000'
  run: '{platoon} verify linear --policy event'
  read: 'out/linear/verify.json'
  match: '"claim": "C2",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  reduce: 'max'
  format: '.3f'
  fast: true
- id: 'verification-summary-c2-max-rho'
  doc: 'docs/verification.md'
  quote: 'max ρ = 14–20'
  expect: '20'
  run: '{platoon} verify linear-queue'
  match: 'C2\s+AV\d\s+max hold-error ratio rho\s+\S+\s+(\S+)'
  reduce: 'max'
  format: '.0f'
  fast: true
- id: 'verification-summary-c2-min-rho'
  doc: 'docs/verification.md'
  quote: 'max ρ = 14–20'
  expect: '14'
  run: '{platoon} verify linear'
  match: 'C2\s+AV\d\s+max hold-error ratio rho\s+\S+\s+(\S+)'
  reduce: 'min'
  format: '.0f'
  fast: true
- id: 'verification-summary-c2-fraction'
  doc: 'docs/verification.md'
  quote: 'with ρ > 1 at 25–28 % of sample instants'
  expect: '28'
  run: '{platoon} verify linear'
  match: 'C2 AV\d: (\S+)% of sample instants have rho > 1'
  reduce: 'max'
  format: '.0f'
  fast: true
- id: 'verification-summary-c3-longitudinal'
  doc: 'docs/verification.md'
  quote: 'longitudinal errors ≤ 0.165 m (radius 0.5)'
  expect: '0.165'
  run: '{platoon} verify linear'
  read: 'out/linear/verify.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "ultimate \|longitudinal error\| \[m\]",'
  reduce: 'max'
  format: '.3f'
  fast: true
- id: 'verification-summary-c3-lateral'
  doc: 'docs/verification.md'
  quote: 'lateral ≤ 0.011 m (radius 0.1)'
  expect: '0.011'
  run: '{platoon} verify linear-queue'
  read: 'out/linear-queue/verify.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "ultimate \|lateral error\| \[m\]",'
  reduce: 'max'
  format: '.3f'
  fast: true
- id: 'verification-c3-av4-lateral'
  doc: 'docs/verification.md'
  quote: '| AV4 | 0.165 m | 0.0101 m | 0.87 s |'
  expect: '0.0101'
  run: '{platoon} verify linear'
  read: 'out/linear/verify.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "ultimate \|lateral error\| \[m\]",\s*"time": [^,]+,\s*"vehicle": "AV4"'
  format: '.4f'
  fast: true
- id: 'verification-c3-av4-settling'
  doc: 'docs/verification.md'
  quote: '| AV4 | 0.165 m | 0.0101 m | 0.87 s |'
  expect: '0.87'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.3.lateral_settling_time'
  format: '.2f'
  fast: true
- id: 'verification-c3-queue-settling-av3'
  doc: 'docs/verification.md'
  quote: '| AV2–AV4 | 0.157–0.165 m | ≤ 0.011 m | 2.29, 2.46, 2.19 s |'
  expect: '2.46'
  run: '{platoon} run linear-queue --out {out}/r'
  json: 'r/summary.json:vehicles.2.lateral_settling_time'
  format: '.2f'
  fast: true
- id: 'verification-trend-linear-b'
  doc: 'docs/verification.md'
  quote: 'b = 0.1658 / 0.1651 / 0.1656 m (triggers 27.4 / 33.1 / 37.5 %)'
  expect: '0.1658'
  run: '{platoon} verify linear --trend'
  json: 'out/linear/verify.json:details.C3-trend.0.bound.0'
  format: '.4f'
- id: 'verification-trend-linear-triggers'
  doc: 'docs/verification.md'
  quote: 'b = 0.1658 / 0.1651 / 0.1656 m (triggers 27.4 / 33.1 / 37.5 %)'
  expect: '37.5'
  run: '{platoon} verify linear --trend'
  json: 'out/linear/verify.json:details.C3-trend.0.triggers_ratio_percent.2'
  format: '.1f'
- id: 'verification-trend-linear-sd-triggers'
  doc: 'docs/verification.md'
  quote: '0.1648 / 0.1651 / 0.1653 m (18.3 / 33.1 / 59.2 %)'
  expect: '59.2'
  run: '{platoon} verify linear --trend'
  json: 'out/linear/verify.json:details.C3-trend.1.triggers_ratio_percent.2'
  format: '.1f'
- id: 'verification-trend-linear-fail-ssigma'
  doc: 'docs/verification.md'
  quote: '**fail by 0.5 mm**, **fail by 0.3 mm**'
  expect: '0.5'
  run: '{platoon} verify linear --trend'
  match: 'trend: b as s_sigma shrinks \[m\]\s+FAIL\s+(\S+)'
  scale: 1000
  format: '.1f'
- id: 'verification-trend-queue-fail-sd'
  doc: 'docs/verification.md'
  quote: '**fail by 0.7 mm**, **fail by 0.8 mm**'
  expect: '0.8'
  run: '{platoon} verify linear-queue --trend'
  match: 'trend: b as s_D shrinks \[m\]\s+FAIL\s+(\S+)'
  scale: 1000
  format: '.1f'
- id: 'verification-trend-queue-sd-triggers'
  doc: 'docs/verification.md'
  quote: '0.1658 / 0.1646 / 0.1654 m (18.7 / 33.9 / 60.9 %)'
  expect: '60.9'
  run: '{platoon} verify linear-queue --trend'
  json: 'out/linear-queue/verify.json:details.C3-trend.1.triggers_ratio_percent.2'
  format: '.1f'
- id: 'verification-trend-counterexample-ssigma'
  doc: 'docs/verification.md'
  quote: '19.70 / 20.01 / 20.10 mm'
  expect: '20.10'
  run: '{platoon} verify linear --policy event --trend --set duration=10 --set metrics.settle_fraction=0.5 --set channel.delay=0.05'
  json: 'out/linear/verify.json:details.C3-trend.0.bound.2'
  scale: 1000
  format: '.2f'
  note: 't_settle = 5 s of 10 s as metrics.settle_fraction = 0.5 (the test sets metrics.t_settle)'
- id: 'verification-trend-counterexample-sd'
  doc: 'docs/verification.md'
  quote: '19.67 / 20.01 / 20.19 mm'
  expect: '20.19'
  run: '{platoon} verify linear --policy event --trend --set duration=10 --set metrics.settle_fraction=0.5 --set channel.delay=0.05'
  json: 'out/linear/verify.json:details.C3-trend.1.bound.2'
  scale: 1000
  format: '.2f'
- id: 'verification-trend-counterexample-triggers'
  doc: 'docs/verification.md'
  quote: 'from 10.6 % to 42.5 %'
  expect: '42.5'
  run: '{platoon} verify linear --policy event --trend --set duration=10 --set metrics.settle_fraction=0.5 --set channel.delay=0.05'
  json: 'out/linear/verify.json:details.C3-trend.1.triggers_ratio_percent.2'
  format: '.1f'
- id: 'verification-c4-self-v0'
  doc: 'docs/verification.md'
  quote: '| linear / self | 909.1 | 892.6 | 0.457 | 408.2 | 893.1 |'
  expect: '909.1'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C4.0.V0'
  format: '.1f'
  fast: true
- id: 'verification-c4-self-beta-over-alpha'
  doc: 'docs/verification.md'
  quote: '| linear / self | 909.1 | 892.6 | 0.457 | 408.2 | 893.1 |'
  expect: '893.1'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C4.0.beta_over_alpha'
  format: '.1f'
  fast: true
- id: 'verification-c4-self-excess'
  doc: 'docs/verification.md'
  quote: '| 893.1 | +7.06 at t = 0.044 s | **fail** |'
  expect: '+7.06'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C4.0.worst_excess'
  format: '+.2f'
  fast: true
- id: 'verification-c4-event-beta'
  doc: 'docs/verification.md'
  quote: '| linear / event | 926.9 | 910.4 | 0.363 | 330.8 | 911.1 | +7.14 |'
  expect: '330.8'
  run: '{platoon} verify linear --policy event'
  json: 'out/linear/verify.json:details.C4.0.beta'
  format: '.1f'
  fast: true
- id: 'verification-c4-guard-beta'
  doc: 'docs/verification.md'
  quote: '| linear / self+guard | 930.9 | 914.4 | 10.2 | 9382 | 916.9 | +12.1 |'
  expect: '9382'
  run: '{platoon} verify linear --policy self+guard'
  json: 'out/linear/verify.json:details.C4.0.beta'
  format: '.0f'
- id: 'verification-c4-guard-excess'
  doc: 'docs/verification.md'
  quote: '| linear / self+guard | 930.9 | 914.4 | 10.2 | 9382 | 916.9 | +12.1 |'
  expect: '+12.1'
  run: '{platoon} verify linear --policy self+guard'
  json: 'out/linear/verify.json:details.C4.0.worst_excess'
  format: '+.1f'
- id: 'verification-c4-queue-beta-over-alpha'
  doc: 'docs/verification.md'
  quote: '| linear-queue / self | 2937 | 2852 | 1000 | 2.95·10⁶ | 2955 | +0.046 |'
  expect: '2955'
  run: '{platoon} verify linear-queue'
  json: 'out/linear-queue/verify.json:details.C4.0.beta_over_alpha'
  format: '.0f'
  fast: true
- id: 'verification-c4-excluded-intervals'
  doc: 'docs/verification.md'
  quote: '(34018 of 50000 intervals excluded for `linear`/`self`)'
  expect: '34018'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C4.0.jump_intervals_excluded'
  fast: true
- id: 'verification-summary-c4-v-settle'
  doc: 'docs/verification.md'
  quote: '(909 → 893 by t = 15 s)'
  expect: '893'
  run: '{platoon} verify linear'
  json: 'out/linear/verify.json:details.C4.0.V_settle'
  format: '.0f'
  fast: true
- id: 'verification-c4-tracking-v-settle-self'
  doc: 'docs/verification.md'
  quote: 'from 16.41 at t = 0 to 5.1–5.3·10⁻⁴ at t = 15 s (`linear`, all three policies'
  expect: '5.1'
  run: '{platoon} verify linear'
  match: 'diagnostic, not asserted: .*?V\(t_settle\) = (\S+), V\(0\)'
  scale: 10000
  format: '.1f'
  fast: true
- id: 'verification-c4-tracking-v-settle-event'
  doc: 'docs/verification.md'
  quote: 'from 16.41 at t = 0 to 5.1–5.3·10⁻⁴ at t = 15 s (`linear`, all three policies'
  expect: '5.3'
  run: '{platoon} verify linear --policy event'
  match: 'diagnostic, not asserted: .*?V\(t_settle\) = (\S+), V\(0\)'
  scale: 10000
  format: '.1f'
  fast: true
- id: 'verification-c4-tracking-v-settle-guard'
  doc: 'docs/verification.md'
  quote: 'from 16.41 at t = 0 to 5.1–5.3·10⁻⁴ at t = 15 s (`linear`, all three policies'
  expect: '5.1'
  run: '{platoon} verify linear --policy self+guard'
  match: 'diagnostic, not asserted: .*?V\(t_settle\) = (\S+), V\(0\)'
  scale: 10000
  format: '.1f'
- id: 'verification-c4-tracking-queue-v0'
  doc: 'docs/verification.md'
  quote: '`linear-queue`: 84.6 → 5.5·10⁻⁴'
  expect: '84.6'
  run: '{platoon} verify linear-queue'
  match: 'diagnostic, not asserted: .*?V\(0\) = (\S+)\)'
  format: '.1f'
  fast: true
- id: 'verification-c4-tracking-queue-v-settle'
  doc: 'docs/verification.md'
  quote: '`linear-queue`: 84.6 → 5.5·10⁻⁴'
  expect: '5.5'
  run: '{platoon} verify linear-queue'
  match: 'diagnostic, not asserted: .*?V\(t_settle\) = (\S+), V\(0\)'
  scale: 10000
  format: '.1f'
  fast: true
- id: 'verification-c4-tracking-crossing'
  doc: 'docs/verification.md'
  quote: 'crosses the exponential envelope by +7.0 at t ≈ 0.044 s'
  expect: '+7.0'
  run: '{platoon} verify linear'
  match: 'same, V without W~ and Theta~ terms\s+viol\.\s+(\S+)'
  format: '+.1f'
  fast: true
- id: 'verification-summary-c6'
  doc: 'docs/verification.md'
  quote: '**holds**: min 9.835 m, spacing never reverses'
  expect: '9.835'
  run: '{platoon} verify linear'
  read: 'out/linear/verify.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.3f'
  fast: true
- id: 'verification-c7-linear8-self-l2-av8'
  doc: 'docs/verification.md'
  quote: '| `linear-8` | self | 1.214 1.007 1.018 0.936 0.987 1.035 1.100 |'
  expect: '1.100'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy self --json v.json'
  read: 'v.json'
  match: '"claim": "C7",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "l2 gain \|\|e_8\|\| / \|\|e_7\|\|",'
  format: '.3f'
- id: 'verification-c7-leader-self-linf-av8'
  doc: 'docs/verification.md'
  quote: '| 1.117 1.028 1.055 1.010 1.021 1.033 1.057 |'
  expect: '1.057'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy self --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json v.json'
  read: 'v.json'
  match: '"claim": "C7",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "peak gain max\|e_8\| / max\|e_7\|",'
  format: '.3f'
- id: 'verification-summary-c7-av8-peak'
  doc: 'docs/verification.md'
  quote: '(ℓ∞ 133 → 181 mm over 8 vehicles with the disturbances off)'
  expect: '181'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy self --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json v.json'
  match: 'C7 AV8: max \|e\| AV7 \S+ m at t = \S+ s, AV8 (\S+) m'
  scale: 1000
  format: '.0f'
- id: 'verification-c7-leader-periodic-l2-av2'
  doc: 'docs/verification.md'
  quote: '| 1.079 1.017 1.053 1.002 1.014 1.024 1.052 |'
  expect: '1.079'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy periodic --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json v.json'
  read: 'v.json'
  match: '"claim": "C7",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "l2 gain \|\|e_2\|\| / \|\|e_1\|\|",'
  format: '.3f'
- id: 'verification-c7-leader-event-linf-av2'
  doc: 'docs/verification.md'
  quote: '| 2.223 0.524 1.071 1.007 1.026 1.030 1.075 |'
  expect: '2.223'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy event --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json v.json'
  read: 'v.json'
  match: '"claim": "C7",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "peak gain max\|e_2\| / max\|e_1\|",'
  format: '.3f'
- id: 'verification-c7-leader-event-av2-peak'
  doc: 'docs/verification.md'
  quote: '(297 mm, ℓ∞ gain 2.2 at the first pair)'
  expect: '297'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy event --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json v.json'
  match: 'C7 AV2: max \|e\| AV1 \S+ m at t = \S+ s, AV2 (\S+) m'
  scale: 1000
  format: '.0f'
- id: 'verification-c7-leader-event-recovery'
  doc: 'docs/verification.md'
  quote: 'the next vehicle recovers (gain 0.52)'
  expect: '0.52'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy event --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json v.json'
  read: 'v.json'
  match: '"claim": "C7",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "peak gain max\|e_3\| / max\|e_2\|",'
  format: '.2f'
- id: 'verification-c7-leader-guard-av7-peak'
  doc: 'docs/verification.md'
  quote: '| 133 149 153 161 163 166 171 181 |'
  expect: '171'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy self+guard --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json v.json'
  match: 'C7 AV8: max \|e\| AV7 (\S+) m'
  scale: 1000
  format: '.0f'
- id: 'verification-freq-cacc-periodic-w1'
  doc: 'docs/verification.md'
  quote: '| periodic | 10.00 | 0.9988 | 0.9957 | 0.9791 | 0.9096–0.9097 |'
  expect: '0.9097'
  run: '{platoon} verify cacc-string --frequency-sweep'
  json: 'out/cacc-string/verify.json:details.C7-frequency.3.pair_gain.*'
  reduce: 'max'
  format: '.4f'
- id: 'verification-freq-cacc-closed-w5'
  doc: 'docs/verification.md'
  quote: '| closed form, periodic | | 0.9988 | 0.9957 | 0.9791 | 0.9096 | 0.7200 | 0.3770 | |'
  expect: '0.3770'
  run: '{platoon} verify cacc-string --frequency-sweep'
  json: 'out/cacc-string/verify.json:details.C7-frequency.5.closed_form_gain'
  format: '.4f'
- id: 'verification-freq-threshold-cacc'
  doc: 'docs/verification.md'
  quote: 'smallest string-stable h: cacc 0.2728 s, acc 3.1627 s'
  expect: '0.2728'
  run: '{platoon} verify cacc-string --frequency-sweep'
  match: 'smallest string-stable h: cacc (\S+) s'
  format: '.4f'
- id: 'verification-freq-threshold-acc'
  doc: 'docs/verification.md'
  quote: 'smallest string-stable h: cacc 0.2728 s, acc 3.1627 s'
  expect: '3.1627'
  run: '{platoon} verify cacc-string --frequency-sweep'
  match: 'smallest string-stable h: cacc \S+ s, acc (\S+) s'
  format: '.4f'
- id: 'verification-freq-closed-form-agreement'
  doc: 'docs/verification.md'
  quote: 'agrees with |Γ(jω)| to 3·10⁻⁴ relative or better'
  expect: '3'
  run: '{platoon} verify cacc-string --frequency-sweep'
  match: '\|measured - closed form\| / closed at w = \S+\s+pass\s+(\S+)'
  reduce: 'max'
  scale: 10000
  format: '.0f'
- id: 'verification-freq-threshold-cacc-finding'
  doc: 'docs/verification.md'
  quote: 'the CACC is string stable for h ≥ 0.273 s'
  expect: '0.273'
  run: '{platoon} verify cacc-string --frequency-sweep'
  match: 'smallest string-stable h: cacc (\S+) s'
  format: '.3f'
- id: 'verification-freq-event-max'
  doc: 'docs/verification.md'
  quote: 'the measured gains exceed 1 at 0.1–0.5 rad/s (up to 1.039)'
  expect: '1.039'
  run: '{platoon} verify cacc-string --policy event --omegas 0.2,0.5'
  json: 'out/cacc-string/verify.json:details.C7-frequency.*.pair_gain.*'
  reduce: 'max'
  format: '.3f'
- id: 'verification-freq-threshold-aperiodic'
  doc: 'docs/verification.md'
  quote: 'without the actuator hold (the closed form for aperiodic policies) the CACC needs 0.244 s'
  expect: '0.244'
  run: '{platoon} verify cacc-string --policy event --omegas 0.2,0.5'
  match: 'smallest string-stable h: cacc (\S+) s'
  format: '.3f'
- id: 'verification-freq-event-triggers'
  doc: 'docs/verification.md'
  quote: '| event | 0.23 | **0.9989–1.0067** |'
  expect: '0.23'
  run: '{platoon} run cacc-string -q --out {out}/r --set trigger.policy=event'
  json: 'r/summary.json:vehicles.*.triggering_ratio_percent'
  reduce: 'mean'
  format: '.2f'
- id: 'verification-freq-self-triggers'
  doc: 'docs/verification.md'
  quote: '| self | 2.40 | 0.9988 | 0.9961 | 0.9862–0.9863 |'
  expect: '2.40'
  run: '{platoon} run cacc-string -q --out {out}/r --set trigger.policy=self'
  json: 'r/summary.json:vehicles.*.triggering_ratio_percent'
  reduce: 'mean'
  format: '.2f'
- id: 'verification-freq-self-w05'
  doc: 'docs/verification.md'
  quote: '(0.9863 against 0.9791 at 0.5 rad/s)'
  expect: '0.9863'
  run: '{platoon} verify cacc-string --policy self --omegas 0.5'
  json: 'out/cacc-string/verify.json:details.C7-frequency.0.pair_gain.*'
  reduce: 'max'
  format: '.4f'
- id: 'verification-freq-paper-periodic-w2'
  doc: 'docs/verification.md'
  quote: '| **1.0597** | **1.1184–1.1186** | 0.9970–0.9971 | **fails** |'
  expect: '1.1186'
  run: '{platoon} verify {repo}/scenarios/linear-8.yaml --policy periodic --omegas 2 --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0 --json v.json'
  json: 'v.json:details.C7-frequency.0.pair_gain.*'
  reduce: 'max'
  format: '.4f'
- id: 'verification-freq-paper-self-triggers'
  doc: 'docs/verification.md'
  quote: '| self | 4.26 | **1.0008–1.0009** |'
  expect: '4.26'
  run: '{platoon} run {repo}/scenarios/linear-8.yaml -q --out {out}/r --set trigger.policy=self --set plant.disturbance.ax1=0 --set plant.disturbance.ax2=0 --set plant.disturbance.ay=0 --set measurement.zeta_bar=0'
  json: 'r/summary.json:vehicles.*.triggering_ratio_percent'
  reduce: 'mean'
  format: '.2f'
- id: 'verification-c4-queue-beta'
  doc: 'docs/verification.md'
  quote: '| linear-queue / self | 2937 | 2852 | 1000 | 2.95·10⁶ | 2955 | +0.046 |'
  expect: '2.95'
  run: '{platoon} verify linear-queue'
  json: 'out/linear-queue/verify.json:details.C4.0.beta'
  scale: 1.0e-06
  format: '.2f'
  fast: true
- id: 'verification-c7-linear-event-linf-av4'
  doc: 'docs/verification.md'
  quote: '| `linear` | event | 1.230 1.000 1.017 | 1.232 1.001 1.045 | |'
  expect: '1.045'
  run: '{platoon} verify linear --policy event'
  read: 'out/linear/verify.json'
  match: '"claim": "C7",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "peak gain max\|e_4\| / max\|e_3\|",'
  format: '.3f'
  fast: true
- id: 'verification-freq-h0-peak'
  doc: 'docs/verification.md'
  quote: 'h = 0 with θ > 0 fails C7 (|Γ| peaks at 1.018 near 1.85 rad/s)'
  expect: '1.018'
  run: '{platoon} verify cacc-string --set controller.cacc.h=0 --omegas 1.85'
  match: 'closed-form sup \|Gamma\(jw\)\|\s+\S+\s+(\S+)'
  format: '.3f'
- id: 'verification-freq-h0-peak-frequency'
  doc: 'docs/verification.md'
  quote: 'h = 0 with θ > 0 fails C7 (|Γ| peaks at 1.018 near 1.85 rad/s)'
  expect: '1.85'
  run: '{platoon} verify cacc-string --set controller.cacc.h=0 --omegas 1.85'
  match: 'at w = (\S+) rad/s \(h = 0 s\)'
  format: '.2f'
- id: 'verification-freq-loss-disagreement'
  doc: 'docs/verification.md'
  quote: 'with the channel''s 50 % Bernoulli loss it is 12 % at 5 rad/s, and the check fails'
  expect: '12'
  run: '{platoon} verify cacc-string --omegas 5 --set channel.loss=bernoulli --set channel.loss_probability=0.5'
  match: '\|measured - closed form\| / closed at w = 5\s+FAIL\s+(\S+)'
  scale: 100
  format: '.0f'
- id: 'reproduction-table1-av1'
  doc: 'docs/reproduction.md'
  quote: '| AV1 | 18185 | 36.37 % | 63.63 % | **16854** | **33.71 %** | 66.29 % |'
  expect: '16854'
  run: '{platoon} run linear --out {out}/r'
  match: '(?m)^\s+AV1\s+(\d+)\s+50000\s'
  fast: true
- id: 'reproduction-table1-av2'
  doc: 'docs/reproduction.md'
  quote: '| AV2 | 44405 | 88.81 % | 11.19 % | **16598** | **33.20 %** | 66.80 % |'
  expect: '16598'
  run: '{platoon} run linear --out {out}/r'
  match: '(?m)^\s+AV2\s+(\d+)\s+50000\s'
  fast: true
- id: 'reproduction-table1-av2-ratio'
  doc: 'docs/reproduction.md'
  quote: '| AV2 | 44405 | 88.81 % | 11.19 % | **16598** | **33.20 %** | 66.80 % |'
  expect: '33.20'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.1.triggering_ratio_percent'
  format: '.2f'
  fast: true
- id: 'reproduction-table1-av3'
  doc: 'docs/reproduction.md'
  quote: '| AV3 | 44439 | 88.88 % | 11.12 % | **16226** | **32.45 %** | 67.55 % |'
  expect: '16226'
  run: '{platoon} run linear --out {out}/r'
  match: '(?m)^\s+AV3\s+(\d+)\s+50000\s'
  fast: true
- id: 'reproduction-table1-av3-reduction'
  doc: 'docs/reproduction.md'
  quote: '| AV3 | 44439 | 88.88 % | 11.12 % | **16226** | **32.45 %** | 67.55 % |'
  expect: '67.55'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.2.reduction_percent'
  format: '.2f'
  fast: true
- id: 'reproduction-table1-av4'
  doc: 'docs/reproduction.md'
  quote: '| AV4 | 44702 | 89.40 % | 10.60 % | **16476** | **32.95 %** | 67.05 % |'
  expect: '16476'
  run: '{platoon} run linear --out {out}/r'
  match: '(?m)^\s+AV4\s+(\d+)\s+50000\s'
  fast: true
- id: 'reproduction-queue-av4'
  doc: 'docs/reproduction.md'
  quote: '16854, 16780, 17019, 17213 triggers'
  expect: '17213'
  run: '{platoon} run linear-queue --out {out}/r'
  match: '(?m)^\s+AV4\s+(\d+)\s+50000\s'
  fast: true
- id: 'reproduction-queue-av4-ratio'
  doc: 'docs/reproduction.md'
  quote: '(33.71 %, 33.56 %, 34.04 %, 34.43 %)'
  expect: '34.43'
  run: '{platoon} run linear-queue --out {out}/r'
  json: 'r/summary.json:vehicles.3.triggering_ratio_percent'
  format: '.2f'
  fast: true
- id: 'reproduction-sampled-av1'
  doc: 'docs/reproduction.md'
  quote: '18583, 18371, 18066, 18396 (37.17 %, 36.74 %, 36.13 %, 36.79 %)'
  expect: '18583'
  run: '{platoon} run linear --set trigger.timing=sampled --out {out}/r'
  match: '(?m)^\s+AV1\s+(\d+)\s+50000\s'
- id: 'reproduction-sampled-av4-ratio'
  doc: 'docs/reproduction.md'
  quote: '18583, 18371, 18066, 18396 (37.17 %, 36.74 %, 36.13 %, 36.79 %)'
  expect: '36.79'
  run: '{platoon} run linear --set trigger.timing=sampled --out {out}/r'
  json: 'r/summary.json:vehicles.3.triggering_ratio_percent'
  format: '.2f'
- id: 'reproduction-av1-sampled-ratio'
  doc: 'docs/reproduction.md'
  quote: '37.2 % sampled, against the paper''s 36.4 %'
  expect: '37.2'
  run: '{platoon} run linear --set trigger.timing=sampled --out {out}/r'
  json: 'r/summary.json:vehicles.0.triggering_ratio_percent'
  format: '.1f'
- id: 'reproduction-literal-self-av4'
  doc: 'docs/reproduction.md'
  quote: '| 328 (19.7 %) | 590 (35.5 %) |'
  expect: '35.5'
  run: '{platoon} run linear --set observer.innovation=predecessor --out {out}/r'
  json: 'r/summary.json:vehicles.3.triggering_ratio_percent'
  format: '.1f'
  fast: true
- id: 'reproduction-literal-self-av2-triggers'
  doc: 'docs/reproduction.md'
  quote: '| `self`, continuous | 639 (38.4 %) | 203 (12.2 %) |'
  expect: '203'
  run: '{platoon} run linear --set observer.innovation=predecessor --out {out}/r'
  json: 'r/summary.json:vehicles.1.triggers'
  fast: true
- id: 'reproduction-literal-self-min-distance'
  doc: 'docs/reproduction.md'
  quote: 'AV2 and AV3 come within 0.097 m at 0.337 s'
  expect: '0.097'
  run: '{platoon} run linear --set observer.innovation=predecessor --out {out}/r'
  json: 'r/summary.json:min_pairwise_distance'
  format: '.3f'
  fast: true
- id: 'reproduction-literal-self-divergence'
  doc: 'docs/reproduction.md'
  quote: 'AV4 is 1061 m off its formation point at 1.664 s'
  expect: '1061'
  run: '{platoon} run linear --set observer.innovation=predecessor --out {out}/r'
  json: 'r/summary.json:divergence.value'
  scale: -1
  format: '.0f'
  fast: true
- id: 'reproduction-literal-sampled-av2'
  doc: 'docs/reproduction.md'
  quote: '| `self`, sampled | 562 (33.8 %) | 99 (5.9 %) |'
  expect: '5.9'
  run: '{platoon} run linear --set observer.innovation=predecessor --set trigger.timing=sampled --out {out}/r'
  json: 'r/summary.json:vehicles.1.triggering_ratio_percent'
  format: '.1f'
- id: 'reproduction-literal-sampled-min-distance'
  doc: 'docs/reproduction.md'
  quote: 'the same: 0.096 m at 0.337 s'
  expect: '0.096'
  run: '{platoon} run linear --set observer.innovation=predecessor --set trigger.timing=sampled --out {out}/r'
  json: 'r/summary.json:min_pairwise_distance'
  format: '.3f'
- id: 'reproduction-literal-event-av4'
  doc: 'docs/reproduction.md'
  quote: '| `event` | 481 (28.9 %) | 117 (7.0 %) | 134 (8.1 %) | 229 (13.8 %) |'
  expect: '229'
  run: '{platoon} run linear --set observer.innovation=predecessor --set trigger.policy=event --out {out}/r'
  json: 'r/summary.json:vehicles.3.triggers'
- id: 'reproduction-literal-event-min-distance'
  doc: 'docs/reproduction.md'
  quote: '0.104 m at 0.337 s, diverged at 1.664 s'
  expect: '0.104'
  run: '{platoon} run linear --set observer.innovation=predecessor --set trigger.policy=event --out {out}/r'
  json: 'r/summary.json:min_pairwise_distance'
  format: '.3f'
- id: 'reproduction-literal-periodic-divergence'
  doc: 'docs/reproduction.md'
  quote: '0.095 m at 0.335 s, diverged at 1.600 s'
  expect: '1.600'
  run: '{platoon} run linear --set observer.innovation=predecessor --set trigger.policy=periodic --out {out}/r'
  json: 'r/summary.json:divergence.t'
  format: '.3f'
- id: 'reproduction-literal-periodic-min-at'
  doc: 'docs/reproduction.md'
  quote: '0.095 m at 0.335 s, diverged at 1.600 s'
  expect: '0.335'
  run: '{platoon} run linear --set observer.innovation=predecessor --set trigger.policy=periodic --out {out}/r'
  json: 'r/summary.json:min_pairwise_at'
  format: '.3f'
- id: 'reproduction-followers-min-interval'
  doc: 'docs/reproduction.md'
  quote: 'and 11.7–14.7 µs for the followers'
  expect: '14.7'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.interval_min'
  reduce: 'max'
  scale: 1000000
  format: '.1f'
  fast: true
- id: 'reproduction-fig2-rms'
  doc: 'docs/reproduction.md'
  quote: 'RMS spacing error 0.042–0.043 m, max 0.157–0.165 m'
  expect: '0.043'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.rms_long_error'
  reduce: 'max'
  format: '.3f'
  fast: true
- id: 'reproduction-fig2-max-av2'
  doc: 'docs/reproduction.md'
  quote: 'RMS spacing error 0.042–0.043 m, max 0.157–0.165 m'
  expect: '0.157'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.1.max_long_error'
  format: '.3f'
  fast: true
- id: 'reproduction-fig2-av1-rms'
  doc: 'docs/reproduction.md'
  quote: 'AV1 to the reference: RMS 0.035 m, max 0.129 m'
  expect: '0.035'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.0.rms_long_error'
  format: '.3f'
  fast: true
- id: 'reproduction-fig2-queue-settling'
  doc: 'docs/reproduction.md'
  quote: 'stay within 0.1 m of y = 5.4 from t = 2.29, 2.46, 2.19 s'
  expect: '2.29'
  run: '{platoon} run linear-queue --out {out}/r'
  json: 'r/summary.json:vehicles.1.lateral_settling_time'
  format: '.2f'
  fast: true
- id: 'reproduction-fig2-linear-settling'
  doc: 'docs/reproduction.md'
  quote: 'linear: all within 0.1 m from t ≤ 1.3 s'
  expect: '1.3'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.lateral_settling_time'
  reduce: 'max'
  format: '.1f'
  fast: true
- id: 'reproduction-fig2-min-distance'
  doc: 'docs/reproduction.md'
  quote: 'min pairwise distance 9.835 m (AV3–AV4 at t = 28.59 s for `linear`'
  expect: '9.835'
  run: '{platoon} run linear --out {out}/r'
  match: 'min pairwise distance (\S+) m'
  fast: true
- id: 'reproduction-fig2-min-distance-time'
  doc: 'docs/reproduction.md'
  quote: 'min pairwise distance 9.835 m (AV3–AV4 at t = 28.59 s for `linear`'
  expect: '28.59'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:min_pairwise_at'
  format: '.2f'
  fast: true
- id: 'reproduction-fig2-queue-min-distance-time'
  doc: 'docs/reproduction.md'
  quote: '28.58 s for `linear-queue`'
  expect: '28.58'
  run: '{platoon} run linear-queue --out {out}/r'
  json: 'r/summary.json:min_pairwise_at'
  format: '.2f'
  fast: true
- id: 'reproduction-fig3-median-max'
  doc: 'docs/reproduction.md'
  quote: '(median 1.78–1.89 ms)'
  expect: '1.89'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.interval_median'
  reduce: 'max'
  scale: 1000
  format: '.2f'
  fast: true
- id: 'reproduction-fig3-max-interval-low'
  doc: 'docs/reproduction.md'
  quote: 'max interval 57.6–63.3 ms for `linear`, 88.3 ms for `linear-queue`'
  expect: '57.6'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.interval_max'
  reduce: 'min'
  scale: 1000
  format: '.1f'
  fast: true
- id: 'reproduction-fig3-max-interval-high'
  doc: 'docs/reproduction.md'
  quote: 'max interval 57.6–63.3 ms for `linear`, 88.3 ms for `linear-queue`'
  expect: '63.3'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.interval_max'
  reduce: 'max'
  scale: 1000
  format: '.1f'
  fast: true
- id: 'reproduction-fig3-queue-max-interval'
  doc: 'docs/reproduction.md'
  quote: 'max interval 57.6–63.3 ms for `linear`, 88.3 ms for `linear-queue`'
  expect: '88.3'
  run: '{platoon} run linear-queue --out {out}/r'
  json: 'r/summary.json:vehicles.*.interval_max'
  reduce: 'max'
  scale: 1000
  format: '.1f'
  fast: true
- id: 'reproduction-fig3-caps'
  doc: 'docs/reproduction.md'
  quote: '(0 caps; max interval'
  expect: '0'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.t_max_caps'
  reduce: 'sum'
  fast: true
- id: 'reproduction-compare-periodic-rms'
  doc: 'docs/reproduction.md'
  quote: '| 200000 | 100.00 | 0.0431 | 0.000 | 0.000 | 1.0000 |'
  expect: '0.0431'
  run: '{platoon} run linear --compare periodic,event,self,self+guard --out {out}/r'
  json: 'r/compare.json:policies.0.rms_long_error_worst'
  format: '.4f'
  fast: true
- id: 'reproduction-compare-event-triggers'
  doc: 'docs/reproduction.md'
  quote: '| event | 49399 | 24.70 | 0.0433 | 1.000 | 0.000 | 1.0000 |'
  expect: '49399'
  run: '{platoon} run linear --compare periodic,event,self,self+guard --out {out}/r'
  json: 'r/compare.json:policies.1.triggers'
  fast: true
- id: 'reproduction-compare-self-rho'
  doc: 'docs/reproduction.md'
  quote: '| self (paper) | 66154 | 33.08 | 0.0433 | 17.559 | 26.907 | 0.0073 |'
  expect: '17.559'
  run: '{platoon} run linear --compare periodic,event,self,self+guard --out {out}/r'
  json: 'r/compare.json:policies.2.hold_error_ratio_max'
  format: '.3f'
  fast: true
- id: 'reproduction-compare-self-rho-fraction'
  doc: 'docs/reproduction.md'
  quote: '| self (paper) | 66154 | 33.08 | 0.0433 | 17.559 | 26.907 | 0.0073 |'
  expect: '26.907'
  run: '{platoon} run linear --compare periodic,event,self,self+guard --out {out}/r'
  match: '(?m)^\s+self\s+\d+\s+\S+\s+\S+\s+\S+\s+(\S+)'
  fast: true
- id: 'reproduction-compare-guard-ratio'
  doc: 'docs/reproduction.md'
  quote: '| self+guard | 95408 | 47.70 | 0.0432 | 1.000 | 0.000 | 0.0073 |'
  expect: '47.70'
  run: '{platoon} run linear --compare periodic,event,self,self+guard --out {out}/r'
  json: 'r/compare.json:policies.3.triggering_ratio_percent'
  format: '.2f'
  fast: true
- id: 'reproduction-compare-queue-event'
  doc: 'docs/reproduction.md'
  quote: 'event 50011 / 25.01 % / 0.0433 (max ρ 1.000)'
  expect: '50011'
  run: '{platoon} run linear-queue --compare periodic,event,self,self+guard --out {out}/r'
  json: 'r/compare.json:policies.1.triggers'
- id: 'reproduction-compare-queue-self-rho'
  doc: 'docs/reproduction.md'
  quote: 'self 67866 / 33.93 % / 0.0432 (max ρ 19.945, 26.5 % of instants over 1)'
  expect: '19.945'
  run: '{platoon} run linear-queue --compare periodic,event,self,self+guard --out {out}/r'
  json: 'r/compare.json:policies.2.hold_error_ratio_max'
  format: '.3f'
- id: 'reproduction-compare-queue-guard'
  doc: 'docs/reproduction.md'
  quote: 'self+guard 96421 / 48.21 % / 0.0432 (max ρ 1.000)'
  expect: '96421'
  run: '{platoon} run linear-queue --compare periodic,event,self,self+guard --out {out}/r'
  json: 'r/compare.json:policies.3.triggers'
- id: 'reproduction-peak-ux'
  doc: 'docs/reproduction.md'
  quote: 'peak |u_x| = 98.3 m/s² for AV1 (10 g)'
  expect: '98.3'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.0.peak_u.0'
  format: '.1f'
  fast: true
- id: 'reproduction-cvode-continuous'
  doc: 'docs/reproduction.md'
  quote: 'AV1 triggers 16854 times with RK4 and 16692 with CVODE'
  expect: '16692'
  run: '{platoon} run linear -q --set integrator.kind=cvode --out {out}/r'
  json: 'r/summary.json:vehicles.0.triggers'
- id: 'reproduction-sampled-noiseless-rk4'
  doc: 'docs/reproduction.md'
  quote: '(AV1: 16485 against 16492)'
  expect: '16485'
  run: '{platoon} run linear -q --set trigger.timing=sampled --set measurement.zeta_bar=0 --out {out}/r'
  json: 'r/summary.json:vehicles.0.triggers'
- id: 'reproduction-sampled-noiseless-cvode'
  doc: 'docs/reproduction.md'
  quote: '(AV1: 16485 against 16492)'
  expect: '16492'
  run: '{platoon} run linear -q --set trigger.timing=sampled --set measurement.zeta_bar=0 --set integrator.kind=cvode --out {out}/r'
  json: 'r/summary.json:vehicles.0.triggers'
- id: 'robustness-finding-self-trigger-count-low'
  doc: 'docs/robustness.md'
  quote: '16,200–16,900 triggers in 50 s'
  expect: '16,200'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.triggers'
  reduce: 'min'
  round: -2
  format: ','
  fast: true
- id: 'robustness-finding-self-trigger-count-high'
  doc: 'docs/robustness.md'
  quote: '16,200–16,900 triggers in 50 s'
  expect: '16,900'
  run: '{platoon} run linear --out {out}/r'
  json: 'r/summary.json:vehicles.*.triggers'
  reduce: 'max'
  round: -2
  format: ','
  fast: true
- id: 'robustness-finding-first-command'
  doc: 'docs/robustness.md'
  quote: 'Its first command is u_x = 37 m/s²'
  expect: '37'
  run: '{platoon} run linear --out {out}/r'
  read: 'r/events.csv'
  match: '(?m)^0\.000000000,1,[^,]*,[^,]*,[^,]*,[^,]*,([^,]+),'
  format: 'g'
  fast: true
- id: 'robustness-finding-first-jerk'
  doc: 'docs/robustness.md'
  quote: 'with |u̇| ≈ 8,800 m/s³ (events.csv at t = 0)'
  expect: '8,800'
  run: '{platoon} run linear --out {out}/r'
  read: 'r/events.csv'
  match: '(?m)^0\.000000000,1,.*,([^,\n]+)$'
  round: -2
  format: ','
  fast: true
- id: 'robustness-matrix-self-nofault-c3'
  doc: 'docs/robustness.md'
  quote: '| no fault | ✓ +1.59e-06 | viol. -16.6 | ✓ +0.0899 | ✗ -7.06 | ✓ +4.83 | 9.83 | fails C4 |'
  expect: '+0.0899'
  run: '{platoon} verify linear --policy self --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '+.3g'
- id: 'robustness-matrix-self-nofault-c2'
  doc: 'docs/robustness.md'
  quote: '| no fault | ✓ +1.59e-06 | viol. -16.6 | ✓ +0.0899 | ✗ -7.06 | ✓ +4.83 | 9.83 | fails C4 |'
  expect: '-16.6'
  run: '{platoon} verify linear --policy self --json v.json'
  read: 'v.json'
  match: '"claim": "C2",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '+.3g'
- id: 'robustness-matrix-self-radio-dies-c3'
  doc: 'docs/robustness.md'
  quote: '| AV2''s radio dies at 20 s | ✓ +1.59e-06 | viol. -17.3 | ✗ -95.6 |'
  expect: '-95.6'
  run: '{platoon} verify linear --policy self --set "faults.radio_outages=[{{vehicle: 2, start: 20, end: .inf}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '+.3g'
- id: 'robustness-finding-radio-dies-self'
  doc: 'docs/robustness.md'
  quote: 'leaves 0.30–0.41 m: a near-collision'
  expect: '0.41'
  run: '{platoon} verify linear --policy self --set "faults.radio_outages=[{{vehicle: 2, start: 20, end: .inf}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.2f'
- id: 'robustness-finding-radio-dies-periodic'
  doc: 'docs/robustness.md'
  quote: 'leaves 0.30–0.41 m: a near-collision'
  expect: '0.30'
  run: '{platoon} verify linear --policy periodic --set "faults.radio_outages=[{{vehicle: 2, start: 20, end: .inf}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.2f'
- id: 'robustness-finding-radio-10s-event'
  doc: 'docs/robustness.md'
  quote: '10 s bring AV2 and AV3 within 1.6–2.1 m'
  expect: '1.6'
  run: '{platoon} verify linear --policy event --set "faults.radio_outages=[{{vehicle: 2, start: 20, end: 30}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.1f'
- id: 'robustness-finding-radio-10s-periodic'
  doc: 'docs/robustness.md'
  quote: '10 s bring AV2 and AV3 within 1.6–2.1 m'
  expect: '2.1'
  run: '{platoon} verify linear --policy periodic --set "faults.radio_outages=[{{vehicle: 2, start: 20, end: 30}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.1f'
- id: 'robustness-finding-radio-5s-self'
  doc: 'docs/robustness.md'
  quote: '5 s break C3 (−1.3 to −2.2 m)'
  expect: '−1.3'
  run: '{platoon} verify linear --policy self --set "faults.radio_outages=[{{vehicle: 2, start: 20, end: 25}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '.1f'
- id: 'robustness-finding-radio-5s-guard'
  doc: 'docs/robustness.md'
  quote: '5 s break C3 (−1.3 to −2.2 m)'
  expect: '−2.2'
  run: '{platoon} verify linear --policy self+guard --set "faults.radio_outages=[{{vehicle: 2, start: 20, end: 25}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '.1f'
- id: 'robustness-finding-radio-2s-guard'
  doc: 'docs/robustness.md'
  quote: '(C3 margin down from 0.09 m to 0.018–0.09 m)'
  expect: '0.018'
  run: '{platoon} verify linear --policy self+guard --set "faults.radio_outages=[{{vehicle: 2, start: 20, end: 22}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '.3f'
- id: 'robustness-finding-link-self'
  doc: 'docs/robustness.md'
  quote: 'C3 fails by 0.46–0.97 m'
  expect: '0.46'
  run: '{platoon} verify linear --policy self --set "faults.link_outages=[{{from: 1, to: 2, start: 20, end: 25}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  scale: -1
  format: '.2f'
- id: 'robustness-finding-link-event'
  doc: 'docs/robustness.md'
  quote: 'C3 fails by 0.46–0.97 m'
  expect: '0.97'
  run: '{platoon} verify linear --policy event --set "faults.link_outages=[{{from: 1, to: 2, start: 20, end: 25}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  scale: -1
  format: '.2f'
- id: 'robustness-finding-sensor-200ms-event'
  doc: 'docs/robustness.md'
  quote: '200 ms break C3 (−0.71 to −0.79 m)'
  expect: '−0.71'
  run: '{platoon} verify linear --policy event --set "faults.sensor_dropouts=[{{vehicle: 2, start: 20, end: 20.2}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '.2f'
- id: 'robustness-finding-sensor-200ms-self'
  doc: 'docs/robustness.md'
  quote: '200 ms break C3 (−0.71 to −0.79 m)'
  expect: '−0.79'
  run: '{platoon} verify linear --policy self --set "faults.sensor_dropouts=[{{vehicle: 2, start: 20, end: 20.2}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '.2f'
- id: 'robustness-finding-sensor-500ms-self'
  doc: 'docs/robustness.md'
  quote: '500 ms bring two vehicles within 2.1–2.2 m'
  expect: '2.1'
  run: '{platoon} verify linear --policy self --set "faults.sensor_dropouts=[{{vehicle: 2, start: 20, end: 20.5}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.1f'
- id: 'robustness-finding-bias-av2'
  doc: 'docs/robustness.md'
  quote: '0.5 m on AV2''s x gives AV2 a longitudinal error of 0.62 m'
  expect: '0.62'
  run: '{platoon} verify linear --policy self --set "faults.sensor_biases=[{{vehicle: 2, bias: [0.5, 0], start: 20, end: .inf}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "ultimate \|longitudinal error\| \[m\]",\s*"time": [^,]+,\s*"vehicle": "AV2"'
  format: '.2f'
- id: 'robustness-finding-bias-av3'
  doc: 'docs/robustness.md'
  quote: 'receives AV2''s biased estimate, 0.66 m (C3 fails by 0.16 m)'
  expect: '0.66'
  run: '{platoon} verify linear --policy self --set "faults.sensor_biases=[{{vehicle: 2, bias: [0.5, 0], start: 20, end: .inf}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "ultimate \|longitudinal error\| \[m\]",\s*"time": [^,]+,\s*"vehicle": "AV3"'
  format: '.2f'
- id: 'robustness-finding-spikes-self'
  doc: 'docs/robustness.md'
  quote: 'leave C3 holding (margin 0.078–0.081 m)'
  expect: '0.078'
  run: '{platoon} verify linear --policy self --set "faults.sensor_spikes=[{{vehicle: 2, probability: 0.01, magnitude: 1, start: 0, end: .inf}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '.3f'
- id: 'robustness-matrix-self-rate50-diverged'
  doc: 'docs/robustness.md'
  quote: '| rate limit 50 m/s³ | – | – | – | – | – | – | **DIVERGED** at 6.91 s (AV4) |'
  expect: '6.91'
  run: '{platoon} verify linear --policy self --set "plant.rate_limit=true" --set "plant.du_max=[50, 50]" --json v.json'
  read: 'v.json'
  match: '"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "not checked: the run diverged"'
  format: '.3g'
- id: 'robustness-matrix-self-rate200-diverged'
  doc: 'docs/robustness.md'
  quote: '| rate limit 200 m/s³ | – | – | – | – | – | – | **DIVERGED** at 6.14 s (AV4) |'
  expect: '6.14'
  run: '{platoon} verify linear --policy self --set "plant.rate_limit=true" --set "plant.du_max=[200, 200]" --json v.json'
  read: 'v.json'
  match: '"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "not checked: the run diverged"'
  format: '.3g'
- id: 'robustness-finding-saturation5-spacing'
  doc: 'docs/robustness.md'
  quote: 'Saturation at 5 m/s² is tolerated (C3 holds, spacing ≥ 8.35 m)'
  expect: '8.35'
  run: '{platoon} verify linear --policy self --set "plant.saturate=true" --set "plant.u_max=[5, 5]" --json v.json'
  read: 'v.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.2f'
- id: 'robustness-finding-saturation3-c3'
  doc: 'docs/robustness.md'
  quote: '(C3 −168 m, spacing 0 m: a collision)'
  expect: '−168'
  run: '{platoon} verify linear --policy self --set "plant.saturate=true" --set "plant.u_max=[3, 3]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '.0f'
- id: 'robustness-matrix-event-saturation5-c2'
  doc: 'docs/robustness.md'
  quote: '| ✗ -0.001 | ✗ -504 | ✓ +0.0897 | ✗ -17.8 | ✓ +3.35 | 8.35 | fails C1, C2, C4 |'
  expect: '-504'
  run: '{platoon} verify linear --policy event --set "plant.saturate=true" --set "plant.u_max=[5, 5]" --json v.json'
  read: 'v.json'
  match: '"claim": "C2",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  format: '+.3g'
- id: 'robustness-finding-event-c2-saturation3'
  doc: 'docs/robustness.md'
  quote: 'fails by up to 3.3·10⁴'
  expect: '3.3'
  run: '{platoon} verify linear --policy event --set "plant.saturate=true" --set "plant.u_max=[3, 3]" --json v.json'
  read: 'v.json'
  match: '"claim": "C2",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  scale: -0.0001
  format: '.1f'
- id: 'robustness-finding-brake-event-c3'
  doc: 'docs/robustness.md'
  quote: 'C3 fails by 0.17–0.28 m'
  expect: '0.28'
  run: '{platoon} verify linear --policy event --set "faults.force_pulses=[{{vehicle: 1, force: [-9000, 0], start: 25, end: 27}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": ([^,]+),'
  reduce: 'min'
  scale: -1
  format: '.2f'
- id: 'robustness-finding-brake-event-av2'
  doc: 'docs/robustness.md'
  quote: 'longitudinal errors to 0.66–0.78 m'
  expect: '0.78'
  run: '{platoon} verify linear --policy event --set "faults.force_pulses=[{{vehicle: 1, force: [-9000, 0], start: 25, end: 27}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C3",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),\s*"pass": \w+,\s*"quantity": "ultimate \|longitudinal error\| \[m\]",\s*"time": [^,]+,\s*"vehicle": "AV2"'
  format: '.2f'
- id: 'robustness-finding-brake-spacing'
  doc: 'docs/robustness.md'
  quote: 'the spacing never drops below 9.2 m'
  expect: '9.2'
  run: '{platoon} verify linear --policy event --set "faults.force_pulses=[{{vehicle: 1, force: [-9000, 0], start: 25, end: 27}}]" --json v.json'
  read: 'v.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.1f'
- id: 'robustness-finding-burst-spacing'
  doc: 'docs/robustness.md'
  quote: 'with the minimum spacing ≥ 8.75 m (9.83 m without faults)'
  expect: '8.75'
  run: '{platoon} verify linear --policy self --set "channel.loss=gilbert-elliott" --set "channel.p_good_to_bad=0.05" --set "channel.p_bad_to_good=0.1" --json v.json'
  read: 'v.json'
  match: '"claim": "C6",\s*"detail": "(?:[^"\\]|\\.)*",\s*(?:"kind": "[^"]*",\s*)?"margin": [^,]+,\s*"measured": ([^,]+),'
  format: '.2f'

# ---- docs/benchmarks-external.md, falsify.md, model.md, scenario-format.md, claims.md, python.md,
# sweeps.md, extending.md --------------------------------------------------------------------

# ---- docs/benchmarks-external.md, the networked variant's findings -----------------------------
- id: benchmarks-external-event-triggers-in-all
  doc: docs/benchmarks-external.md
  quote: "(365 triggers in all)"
  expect: "365"
  run: '{platoon} run {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=event --out {out}/r'
  match: '(?m)^  AV\d+\s+(\d+)\s+\d+\s+[0-9.]+\s+[0-9.]+$'
  reduce: sum
  format: ","
  fast: true
- id: benchmarks-external-event-timeout
  doc: docs/benchmarks-external.md
  quote: "the 15 ms timeout then also drops a *connected* neighbour"
  expect: "15"
  note: controller.lti.timeout of the scenario (1.5 T_p), as show-config prints it
  run: '{platoon} show-config {repo}/examples/benchmarks/arch-plad01.yaml'
  match: '(?m)^\s+timeout: ([0-9.e-]+)$'
  scale: 1000
  format: ".0f"
- id: benchmarks-external-event-e2-ratio
  doc: docs/benchmarks-external.md
  quote: "which is why e2 and e3 are 4.6 times larger than under `periodic`"
  expect: "4.6"
  note: min e2 under event over min e2 under periodic (BND50-e2's measured value)
  run: |-
    {platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/p.json > /dev/null 2>&1
    {platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy event --json {out}/e.json > /dev/null 2>&1
    python3 - <<'EOF'
    import json
    def low(f, q):
        return [v['measured'] for v in json.load(open(f))['verdicts'] if v['quantity'].startswith(q)][0]
    for e in ('e2', 'e3'):
        print('ratio', e, low('e.json', 'BND50-' + e + ':') / low('p.json', 'BND50-' + e + ':'))
    EOF
  match: 'ratio e2 ([0-9.]+)'
  format: ".1f"
- id: benchmarks-external-event-e3-ratio
  doc: docs/benchmarks-external.md
  quote: "which is why e2 and e3 are 4.6 times larger than under `periodic`"
  expect: "4.6"
  run: |-
    {platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/p.json > /dev/null 2>&1
    {platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy event --json {out}/e.json > /dev/null 2>&1
    python3 - <<'EOF'
    import json
    def low(f, q):
        return [v['measured'] for v in json.load(open(f))['verdicts'] if v['quantity'].startswith(q)][0]
    for e in ('e2', 'e3'):
        print('ratio', e, low('e.json', 'BND50-' + e + ':') / low('p.json', 'BND50-' + e + ':'))
    EOF
  match: 'ratio e3 ([0-9.]+)'
  format: ".1f"
- id: benchmarks-external-verify-exit
  doc: docs/benchmarks-external.md
  quote: "`verify` exits 3 on this scenario"
  expect: "3"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/v.json > /dev/null 2>&1; echo "exit=$?"'
  match: 'exit=(\d+)'
- id: benchmarks-external-c3-default-bound
  doc: docs/benchmarks-external.md
  quote: "C3's default ultimate bound (0.5 m after t_settle = 6 s)"
  expect: "0.5"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/v.json'
  match: 'C3\s+AV\d+\s+ultimate \|longitudinal error\| \[m\]\s+\S+\s+\S+\s+(\S+)'
  reduce: max
  format: ".1f"
  fast: true
- id: benchmarks-external-c3-t-settle
  doc: docs/benchmarks-external.md
  quote: "C3's default ultimate bound (0.5 m after t_settle = 6 s)"
  expect: "6"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/v.json'
  match: 'from t_settle = ([0-9.]+) s'
  fast: true
- id: benchmarks-external-c7-l2-e2-over-e1
  doc: docs/benchmarks-external.md
  quote: "AV2's, the benchmark's e2 over e1, is 1.23"
  expect: "1.23"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --policy periodic --json {out}/v.json'
  match: 'C7\s+AV3\s+l2 gain \S+ / \S+\s+\S+\s+(\S+)'
  format: ".2f"
  fast: true
- id: benchmarks-external-falsifier-evaluations
  doc: docs/benchmarks-external.md
  quote: "in 2,000 evaluations (29.2 s on 2 cores)"
  expect: "2,000"
  run: '{platoon} falsify {repo}/examples/falsify/plad01-bnd30.yaml -q -j 2 --out {out}/f'
  json: "f/result.json:evaluations"
  format: ","

# ---- docs/benchmarks-external.md, the sweep of the networked variant ----------------------------
- id: benchmarks-external-sweep-cases
  doc: docs/benchmarks-external.md
  quote: "40 cases drawn over the policy"
  expect: "40"
  note: the sweep's results summarised by the inline python (every entry of this block shares the command)
  run: &arch_sweep |-
    {platoon} sweep {repo}/examples/sweeps/arch-plad01.yaml -j 2 -q --out {out}/s > /dev/null 2>&1
    python3 - <<'EOF'
    import json
    R = [json.loads(l) for l in open('s/results.jsonl')]
    ev = [r for r in R if r['params']['trigger.policy'] == 'event']
    ne = [r for r in R if r['params']['trigger.policy'] != 'event']
    bad = [r for r in ev if not r['claims']['bounds']['pass']]
    worst = min(R, key=lambda r: r['claims']['bounds']['worst_margin'])
    print('cases', len(R))
    print('c1_pass', sum(r['claims']['C1']['pass'] for r in R))
    print('nonevent_bounds_pass', sum(r['claims']['bounds']['pass'] for r in ne), 'of', len(ne))
    print('event_bounds_fail', len(bad), 'of', len(ev))
    print('fail_timeout_min', min(r['params']['controller.lti.timeout'] for r in bad))
    print('fail_timeout_max', max(r['params']['controller.lti.timeout'] for r in bad))
    print('worst_case', worst['index'], 'timeout', worst['params']['controller.lti.timeout'])
    if worst['claims']['bounds']['worst_what'].startswith('BND30-e3'):
        print('worst_e3', worst['claims']['bounds']['worst_margin'] - 30)
    EOF
  match: '(?m)^cases (\d+)$'
- id: benchmarks-external-sweep-c1-every-case
  doc: docs/benchmarks-external.md
  quote: "40 cases drawn over the policy"
  expect: "40"
  note: the cases whose C1 passes (C1 holds in every case)
  run: *arch_sweep
  match: '(?m)^c1_pass (\d+)$'
- id: benchmarks-external-sweep-nonevent-pass
  doc: docs/benchmarks-external.md
  quote: "hold in all 26 cases under `periodic`, `self` and `self+guard`"
  expect: "26"
  note: the cases under those policies whose bounds pass (all of them)
  run: *arch_sweep
  match: '(?m)^nonevent_bounds_pass (\d+) of \1$'
- id: benchmarks-external-sweep-event-fail
  doc: docs/benchmarks-external.md
  quote: "fail in 9 of the 14 under `event`"
  expect: "9"
  run: *arch_sweep
  match: '(?m)^event_bounds_fail (\d+) of'
- id: benchmarks-external-sweep-event-cases
  doc: docs/benchmarks-external.md
  quote: "fail in 9 of the 14 under `event`"
  expect: "14"
  run: *arch_sweep
  match: '(?m)^event_bounds_fail \d+ of (\d+)$'
- id: benchmarks-external-sweep-fail-timeout-min
  doc: docs/benchmarks-external.md
  quote: "each with a timeout between 0.07 and 0.19 s"
  expect: "0.07"
  run: *arch_sweep
  match: '(?m)^fail_timeout_min ([0-9.]+)$'
  format: ".2f"
- id: benchmarks-external-sweep-fail-timeout-max
  doc: docs/benchmarks-external.md
  quote: "each with a timeout between 0.07 and 0.19 s"
  expect: "0.19"
  run: *arch_sweep
  match: '(?m)^fail_timeout_max ([0-9.]+)$'
  format: ".2f"
- id: benchmarks-external-sweep-stale-for-up-to
  doc: docs/benchmarks-external.md
  quote: "(predicted with their held input for up to 0.19 s)"
  expect: "0.19"
  run: *arch_sweep
  match: '(?m)^fail_timeout_max ([0-9.]+)$'
  format: ".2f"
- id: benchmarks-external-sweep-worst-case
  doc: docs/benchmarks-external.md
  quote: "the worst, case 29 (timeout 0.10 s)"
  expect: "29"
  run: *arch_sweep
  match: '(?m)^worst_case (\d+) '
- id: benchmarks-external-sweep-worst-timeout
  doc: docs/benchmarks-external.md
  quote: "the worst, case 29 (timeout 0.10 s)"
  expect: "0.10"
  run: *arch_sweep
  match: '(?m)^worst_case \d+ timeout ([0-9.]+)$'
  format: ".2f"
- id: benchmarks-external-sweep-worst-e3
  doc: docs/benchmarks-external.md
  quote: "reaches e3 = −46.6 m, violating BND42 and BND30"
  expect: "−46.6"
  run: *arch_sweep
  match: '(?m)^worst_e3 (\S+)$'
  format: ".1f"
- id: benchmarks-external-sweep-worst-closest
  doc: docs/benchmarks-external.md
  quote: "brings AV3 and AV4 within 3.4 m of each other (C6 fails too when that case is verified)"
  expect: "3.4"
  run: '{platoon} sweep {repo}/examples/sweeps/arch-plad01.yaml -j 2 -q --out {out}/s > /dev/null 2>&1; {platoon} verify {out}/s/failing-case-29.yaml --json {out}/v.json'
  match: 'C6\s+all\s+min pairwise distance \[m\]\s+FAIL\s+(\S+)'
  format: ".1f"

# ---- docs/benchmarks-external.md, the Plexe table ------------------------------------------------
- id: benchmarks-external-plexe-cacc-string-gamma-05
  doc: docs/benchmarks-external.md
  quote: "| `cacc-string` | 0.1 | 0.2728 s; 3.1627 s | 0.9791 / 0.9097 / 0.7201 | 0.9713 |"
  expect: "0.9791"
  run: '{platoon} verify cacc-string --frequency-sweep --json {out}/v.json'
  match: 'max \|Gamma\(j0.5\)\| measured\s+\S+\s+(\S+)'
  format: ".4f"
- id: benchmarks-external-plexe-cacc-string-gamma-1
  doc: docs/benchmarks-external.md
  quote: "| `cacc-string` | 0.1 | 0.2728 s; 3.1627 s | 0.9791 / 0.9097 / 0.7201 | 0.9713 |"
  expect: "0.9097"
  run: '{platoon} verify cacc-string --frequency-sweep --json {out}/v.json'
  match: 'max \|Gamma\(j1\)\| measured\s+\S+\s+(\S+)'
  format: ".4f"
- id: benchmarks-external-plexe-cacc-string-gamma-2
  doc: docs/benchmarks-external.md
  quote: "| `cacc-string` | 0.1 | 0.2728 s; 3.1627 s | 0.9791 / 0.9097 / 0.7201 | 0.9713 |"
  expect: "0.7201"
  run: '{platoon} verify cacc-string --frequency-sweep --json {out}/v.json'
  match: 'max \|Gamma\(j2\)\| measured\s+\S+\s+(\S+)'
  format: ".4f"
- id: benchmarks-external-plexe-cacc-string-l2
  doc: docs/benchmarks-external.md
  quote: "| `cacc-string` | 0.1 | 0.2728 s; 3.1627 s | 0.9791 / 0.9097 / 0.7201 | 0.9713 |"
  expect: "0.9713"
  run: '{platoon} verify cacc-string --frequency-sweep --json {out}/v.json'
  match: 'C7\s+AV3\s+l2 gain \S+ / \S+\s+\S+\s+(\S+)'
  format: ".4f"
- id: benchmarks-external-plexe-defaults-gamma-05
  doc: docs/benchmarks-external.md
  quote: "| Plexe's defaults | 0.5 | 0.3008 s; 3.1628 s | 0.9809 / 0.9142 / 0.7152 | 0.9739 |"
  expect: "0.9809"
  run: '{platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/v.json'
  match: 'max \|Gamma\(j0.5\)\| measured\s+\S+\s+(\S+)'
  format: ".4f"
- id: benchmarks-external-plexe-defaults-gamma-1
  doc: docs/benchmarks-external.md
  quote: "| Plexe's defaults | 0.5 | 0.3008 s; 3.1628 s | 0.9809 / 0.9142 / 0.7152 | 0.9739 |"
  expect: "0.9142"
  run: '{platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/v.json'
  match: 'max \|Gamma\(j1\)\| measured\s+\S+\s+(\S+)'
  format: ".4f"
- id: benchmarks-external-plexe-defaults-gamma-2
  doc: docs/benchmarks-external.md
  quote: "| Plexe's defaults | 0.5 | 0.3008 s; 3.1628 s | 0.9809 / 0.9142 / 0.7152 | 0.9739 |"
  expect: "0.7152"
  run: '{platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/v.json'
  match: 'max \|Gamma\(j2\)\| measured\s+\S+\s+(\S+)'
  format: ".4f"
- id: benchmarks-external-plexe-defaults-l2
  doc: docs/benchmarks-external.md
  quote: "| Plexe's defaults | 0.5 | 0.3008 s; 3.1628 s | 0.9809 / 0.9142 / 0.7152 | 0.9739 |"
  expect: "0.9739"
  run: '{platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/v.json'
  match: 'C7\s+AV3\s+l2 gain \S+ / \S+\s+\S+\s+(\S+)'
  format: ".4f"
- id: benchmarks-external-plexe-more-headway
  doc: docs/benchmarks-external.md
  quote: "The slower drive line needs 10 % more headway"
  expect: "10"
  note: Plexe's smallest string-stable CACC headway over cacc-string's, less 1, in per cent
  run: |-
    {platoon} verify cacc-string --frequency-sweep --json {out}/a.json > a.txt 2>&1
    {platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/b.json > b.txt 2>&1
    python3 - <<'EOF'
    import re
    h = [float(re.search(r'smallest string-stable h: cacc ([0-9.]+) s', open(f).read()).group(1)) for f in ('a.txt', 'b.txt')]
    print('more headway', (h[1] / h[0] - 1) * 100)
    EOF
  match: 'more headway ([0-9.]+)'
  format: ".0f"
- id: benchmarks-external-plexe-closed-form-cacc-string
  doc: docs/benchmarks-external.md
  quote: "agrees with the closed form to 3·10⁻⁴ (C7-frequency asserts both)"
  expect: "3·10⁻⁴"
  run: '{platoon} verify cacc-string --frequency-sweep --json {out}/v.json'
  match: '\|measured - closed form\| / closed at w = \S+\s+\S+\s+(\S+)'
  reduce: max
  format: "·10"
- id: benchmarks-external-plexe-closed-form-plexe
  doc: docs/benchmarks-external.md
  quote: "agrees with the closed form to 3·10⁻⁴ (C7-frequency asserts both)"
  expect: "3·10⁻⁴"
  run: '{platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/v.json'
  match: '\|measured - closed form\| / closed at w = \S+\s+\S+\s+(\S+)'
  reduce: max
  format: "·10"
- id: benchmarks-external-plexe-acc-threshold-cacc-string
  doc: docs/benchmarks-external.md
  quote: "(3.1627 s against 3.1628 s)"
  expect: "3.1627"
  run: '{platoon} verify cacc-string --frequency-sweep --json {out}/v.json'
  match: 'smallest string-stable h: cacc [0-9.]+ s, acc ([0-9.]+) s'
  format: ".4f"
- id: benchmarks-external-plexe-acc-threshold-plexe
  doc: docs/benchmarks-external.md
  quote: "(3.1627 s against 3.1628 s)"
  expect: "3.1628"
  run: '{platoon} verify {repo}/examples/benchmarks/plexe-cacc.yaml --frequency-sweep --json {out}/v.json'
  match: 'smallest string-stable h: cacc [0-9.]+ s, acc ([0-9.]+) s'
  format: ".4f"

# ---- docs/falsify.md -------------------------------------------------------------------------
- id: falsify-plad01-evaluations
  doc: docs/falsify.md
  quote: "2,000 evaluations in 29.2 s, worst e_1 = −26.8503 m at t = 13.75 s"
  expect: "2,000"
  run: '{platoon} falsify {repo}/examples/falsify/plad01-bnd30.yaml -q -j 2 --out {out}/f'
  json: "f/result.json:evaluations"
  format: ","
- id: falsify-plad01-e1
  doc: docs/falsify.md
  quote: "2,000 evaluations in 29.2 s, worst e_1 = −26.8503 m at t = 13.75 s"
  expect: "−26.8503"
  run: '{platoon} falsify {repo}/examples/falsify/plad01-bnd30.yaml -q -j 2 --out {out}/f'
  json: "f/result.json:worst.margin"
  offset: -30
  format: ".4f"
- id: falsify-plad01-time
  doc: docs/falsify.md
  quote: "2,000 evaluations in 29.2 s, worst e_1 = −26.8503 m at t = 13.75 s"
  expect: "13.75"
  run: '{platoon} falsify {repo}/examples/falsify/plad01-bnd30.yaml -q -j 2 --out {out}/f'
  json: "f/result.json:worst.time"
  format: ".2f"
- id: falsify-plad01-e3-worst
  doc: docs/falsify.md
  quote: "(examples/falsify/plad01-bnd30-e3.yaml) the falsifier reaches −9.2964 m"
  expect: "−9.2964"
  note: the e3 example's result and its local searches, summarised by the inline python
  run: &e3_search |-
    {platoon} falsify {repo}/examples/falsify/plad01-bnd30-e3.yaml -q -j 2 --out {out}/f > /dev/null 2>&1
    python3 - <<'EOF'
    import json
    r = json.load(open('f/result.json'))
    H = [json.loads(l) for l in open('f/history.jsonl')]
    best = [min(h['margin'] for h in H if h['start'] == s['start']) for s in r['local_searches']]
    ends = [round(b, 6) for b in best]
    common = max(set(ends), key=ends.count)
    print('worst_e3', r['worst']['margin'] - 30)
    print('evaluations', r['evaluations'])
    print('local_minimum_e3', common - 30, 'searches', ends.count(common), 'of', len(ends))
    for s in r['local_searches']:
        print('search', s['start'], s['evaluations'], s['nlopt_result'])
    EOF
  match: '(?m)^worst_e3 (\S+)$'
  format: ".4f"
- id: falsify-plad01-e3-local-minimum
  doc: docs/falsify.md
  quote: "three of its four local searches end in that same local minimum, −5.3952 m"
  expect: "−5.3952"
  run: *e3_search
  match: '(?m)^local_minimum_e3 (\S+) searches 3 of 4$'
  format: ".4f"
- id: falsify-plad01-e3-stopped-after
  doc: docs/falsify.md
  quote: "stops after 415 of its 450 when NLopt reports that rounding limits further progress (`ROUNDOFF_LIMITED` in result.json's `local_searches`; 1,965 evaluations in all)"
  expect: "415"
  note: the local search that did not use its whole budget
  run: *e3_search
  match: '(?m)^search \d+ (\d+) (?!MAXEVAL_REACHED)\S+$'
- id: falsify-plad01-e3-stop-reason
  doc: docs/falsify.md
  quote: "stops after 415 of its 450 when NLopt reports that rounding limits further progress (`ROUNDOFF_LIMITED` in result.json's `local_searches`; 1,965 evaluations in all)"
  expect: "ROUNDOFF_LIMITED"
  run: *e3_search
  match: '(?m)^search \d+ \d+ ((?!MAXEVAL_REACHED)\S+)$'
- id: falsify-plad01-e3-search-budget
  doc: docs/falsify.md
  quote: "stops after 415 of its 450 when NLopt reports that rounding limits further progress (`ROUNDOFF_LIMITED` in result.json's `local_searches`; 1,965 evaluations in all)"
  expect: "450"
  run: *e3_search
  match: '(?m)^search \d+ (\d+) MAXEVAL_REACHED$'
  reduce: max
- id: falsify-plad01-e3-evaluations
  doc: docs/falsify.md
  quote: "stops after 415 of its 450 when NLopt reports that rounding limits further progress (`ROUNDOFF_LIMITED` in result.json's `local_searches`; 1,965 evaluations in all)"
  expect: "1,965"
  run: *e3_search
  match: '(?m)^evaluations (\d+)$'
  format: ","
- id: falsify-plad01-e3-corners-20
  doc: docs/falsify.md
  quote: "with `evaluations: 300` and `search: {global: 40, corners: 20, starts: 2}` reaches −9.2962 m"
  expect: "−9.2962"
  note: the e3 example with the budget and search the doc names (its base made absolute)
  run: "sed -e 's|^base: .*|base: {repo}/examples/benchmarks/arch-plad01.yaml|' -e 's|^evaluations: .*|evaluations: 300|' -e 's|^search: .*|search: {{global: 40, corners: 20, starts: 2}}|' {repo}/examples/falsify/plad01-bnd30-e3.yaml > {out}/spec.yaml && {platoon} falsify {out}/spec.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  offset: -30
  format: ".4f"
- id: falsify-plad01-e3-corners-40
  doc: docs/falsify.md
  quote: "with `corners: 40` −8.3514 m"
  expect: "−8.3514"
  run: "sed -e 's|^base: .*|base: {repo}/examples/benchmarks/arch-plad01.yaml|' -e 's|^evaluations: .*|evaluations: 300|' -e 's|^search: .*|search: {{global: 40, corners: 40, starts: 2}}|' {repo}/examples/falsify/plad01-bnd30-e3.yaml > {out}/spec.yaml && {platoon} falsify {out}/spec.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  offset: -30
  format: ".4f"
- id: falsify-plad01-e3-budget-150-corners
  doc: docs/falsify.md
  quote: "150 evaluations with `{global: 20, corners: 10, starts: 1}` −7.6352 m"
  expect: "−7.6352"
  run: "sed -e 's|^base: .*|base: {repo}/examples/benchmarks/arch-plad01.yaml|' -e 's|^evaluations: .*|evaluations: 150|' -e 's|^search: .*|search: {{global: 20, corners: 10, starts: 1}}|' {repo}/examples/falsify/plad01-bnd30-e3.yaml > {out}/spec.yaml && {platoon} falsify {out}/spec.yaml -q -j 2 --out {out}/f"
  json: "f/result.json:worst.margin"
  offset: -30
  format: ".4f"
- id: falsify-plan01-evaluations
  doc: docs/falsify.md
  quote: "lasting up to 20 s): 2,000 evaluations in 29–30 s"
  expect: "2,000"
  run: '{platoon} falsify {repo}/examples/falsify/plan01-bnd30.yaml -q -j 2 --out {out}/f'
  json: "f/result.json:evaluations"
  format: ","
- id: falsify-plan01-e1
  doc: docs/falsify.md
  quote: "worst e_1 = −25.5371 m at t = 18.5 s (margin 4.46291)"
  expect: "−25.5371"
  run: '{platoon} falsify {repo}/examples/falsify/plan01-bnd30.yaml -q -j 2 --out {out}/f'
  json: "f/result.json:worst.margin"
  offset: -30
  format: ".4f"
- id: falsify-plan01-time
  doc: docs/falsify.md
  quote: "worst e_1 = −25.5371 m at t = 18.5 s (margin 4.46291)"
  expect: "18.5"
  run: '{platoon} falsify {repo}/examples/falsify/plan01-bnd30.yaml -q -j 2 --out {out}/f'
  json: "f/result.json:worst.time"
  format: ".1f"
- id: falsify-plan01-loss-start
  doc: docs/falsify.md
  quote: "its loss starting at 18.59 s — after the minimum"
  expect: "18.59"
  run: '{platoon} falsify {repo}/examples/falsify/plan01-bnd30.yaml -q -j 2 --out {out}/f'
  read: "f/result.json"
  match: '"outages\[0\]\.start": ([0-9.]+)'
  format: ".2f"
- id: falsify-plaa01-evaluations
  doc: docs/falsify.md
  quote: "2,000 evaluations in 26–33 s (two runs), worst e_1 = −27.2638 m at t = 13.51 s"
  expect: "2,000"
  run: &plaa01 |-
    {platoon} falsify {repo}/examples/falsify/plaa01-bnd30.yaml -q -j 2 --out {out}/f > /dev/null 2>&1
    python3 - <<'EOF'
    import json
    r = json.load(open('f/result.json'))
    x = r['worst']['x']
    w = sorted((x['outages[%d].start' % k], x['outages[%d].start' % k] + x['outages[%d].length' % k]) for k in range(4))
    lo, hi, n = w[0][0], w[0][1], 1
    for s, e in w[1:]:
        if s <= hi:
            hi, n = max(hi, e), n + 1
    print('evaluations', r['evaluations'])
    print('worst_e1', r['worst']['margin'] - 30, 'time', r['worst']['time'])
    print('disconnected', lo, 'to', hi, 'windows', n)
    for s, e in w:
        if s > hi:
            print('later_window_start', s)
    EOF
  match: '(?m)^evaluations (\d+)$'
  format: ","
- id: falsify-plaa01-e1
  doc: docs/falsify.md
  quote: "2,000 evaluations in 26–33 s (two runs), worst e_1 = −27.2638 m at t = 13.51 s"
  expect: "−27.2638"
  run: *plaa01
  match: '(?m)^worst_e1 (\S+) time'
  format: ".4f"
- id: falsify-plaa01-time
  doc: docs/falsify.md
  quote: "2,000 evaluations in 26–33 s (two runs), worst e_1 = −27.2638 m at t = 13.51 s"
  expect: "13.51"
  run: *plaa01
  match: '(?m)^worst_e1 \S+ time (\S+)$'
  format: ".2f"
- id: falsify-plaa01-disconnected-from
  doc: docs/falsify.md
  quote: "keep the followers disconnected from 0.13 s to 9.88 s (three overlapping windows"
  expect: "0.13"
  note: the union of the loss windows that overlap the first one
  run: *plaa01
  match: '(?m)^disconnected (\S+) to'
  format: ".2f"
- id: falsify-plaa01-disconnected-to
  doc: docs/falsify.md
  quote: "keep the followers disconnected from 0.13 s to 9.88 s (three overlapping windows"
  expect: "9.88"
  run: *plaa01
  match: '(?m)^disconnected \S+ to (\S+) windows 3$'
  format: ".2f"
- id: falsify-plaa01-fourth-window
  doc: docs/falsify.md
  quote: "the fourth starts at 19.8 s, after the minimum"
  expect: "19.8"
  run: *plaa01
  match: '(?m)^later_window_start (\S+)$'
  format: ".1f"

# ---- docs/model.md -----------------------------------------------------------------------------
- id: model-predecessor-observer-collision
  doc: docs/model.md
  quote: "(it does not: the platoon collides within 0.34 s"
  expect: "0.34"
  run: '{platoon} run linear --set observer.innovation=predecessor --out {out}/r'
  match: 'min pairwise distance [0-9.]+ m \(AV\d+-AV\d+ at t = ([0-9.]+) s\)'
  format: ".2f"
  fast: true
- id: model-cacc-threshold
  doc: docs/model.md
  quote: "(docs/verification.md: 0.273 s for CACC, 3.163 s for ACC at the `cacc-string` constants)"
  expect: "0.273"
  run: '{platoon} verify cacc-string --policy periodic --frequency-sweep --json {out}/v.json'
  match: 'smallest string-stable h: cacc ([0-9.]+) s'
  format: ".3f"
- id: model-acc-threshold
  doc: docs/model.md
  quote: "(docs/verification.md: 0.273 s for CACC, 3.163 s for ACC at the `cacc-string` constants)"
  expect: "3.163"
  run: '{platoon} verify cacc-string --policy periodic --frequency-sweep --json {out}/v.json'
  match: 'smallest string-stable h: cacc [0-9.]+ s, acc ([0-9.]+) s'
  format: ".3f"
- id: model-cacc-closed-form-agreement
  doc: docs/model.md
  quote: "agrees with it to 3·10⁻⁴ under `periodic`"
  expect: "3·10⁻⁴"
  run: '{platoon} verify cacc-string --policy periodic --frequency-sweep --json {out}/v.json'
  match: '\|measured - closed form\| / closed at w = \S+\s+\S+\s+(\S+)'
  reduce: max
  format: "·10"
- id: model-sampled-over-continuous-noiseless
  doc: docs/model.md
  quote: "with ζ̄ = 0, `sampled` triggers ~4× more often than `continuous`"
  expect: "4"
  note: the platoon's triggers under sampled timing over those under continuous (linear, self)
  run: &timing_ratio |-
    for z in 0 0.02; do for t in continuous sampled; do {platoon} run linear --set measurement.zeta_bar=$z --set trigger.timing=$t --out {out}/r-$z-$t > /dev/null 2>&1; done; done
    python3 - <<'EOF'
    import json
    def n(z, t):
        return sum(v['triggers'] for v in json.load(open('r-%s-%s/summary.json' % (z, t)))['vehicles'])
    for z in ('0', '0.02'):
        print('sampled/continuous zeta_bar', z, n(z, 'sampled') / n(z, 'continuous'))
    EOF
  match: 'sampled/continuous zeta_bar 0 ([0-9.]+)'
  format: ".0f"
- id: model-sampled-over-continuous-noise
  doc: docs/model.md
  quote: "ζ̄ = 0.02 m the noise dominates u̇̂ and the ratio falls to ~1.1×"
  expect: "1.1"
  run: *timing_ratio
  match: 'sampled/continuous zeta_bar 0.02 ([0-9.]+)'
  format: ".1f"
- id: model-min-inter-event-time
  doc: docs/model.md
  quote: "why the minimum inter-event time is ~7 µs"
  expect: "7"
  note: the smallest interval of linear's run (7.3 µs)
  run: '{platoon} run linear --out {out}/r'
  json: "r/summary.json:vehicles.*.interval_min"
  reduce: min
  scale: 1e6
  format: ".0f"
  fast: true
- id: model-min-inter-event-time-within
  doc: docs/model.md
  quote: "reached in the first 12 ms of the start-up transient"
  expect: "12"
  note: every vehicle's shortest interval is reached before this many ms (the latest instant, rounded up)
  run: |-
    {platoon} run linear --out {out}/r > /dev/null 2>&1
    python3 - <<'EOF'
    import json, math
    print('within_ms', math.ceil(1000 * max(v['interval_min_at'] for v in json.load(open('r/summary.json'))['vehicles'])))
    EOF
  match: 'within_ms (\d+)'
- id: model-lti-cacc-peak-gains
  doc: docs/model.md
  quote: "(C7's peak gains 0.98 and below)"
  expect: "0.98"
  run: '{platoon} verify lti-cacc --json {out}/v.json'
  match: 'C7\s+AV(?:[3-9]|\d\d+)\s+peak gain \S+ / \S+\s+\S+\s+(\S+)'
  reduce: max
  format: ".2f"

# ---- docs/scenario-format.md -----------------------------------------------------------------------
- id: scenario-format-settle-linear
  doc: docs/scenario-format.md
  quote: "15 s of `linear`'s 50 s, 40 s of `cacc-string`'s 100 s"
  expect: "15"
  run: '{platoon} run linear --out {out}/r'
  match: 'Tracking \(after t_settle = ([0-9.]+) s'
  fast: true
- id: scenario-format-duration-linear
  doc: docs/scenario-format.md
  quote: "15 s of `linear`'s 50 s, 40 s of `cacc-string`'s 100 s"
  expect: "50"
  run: '{platoon} run linear --out {out}/r'
  json: "r/summary.json:duration"
  format: ".0f"
  fast: true
- id: scenario-format-settle-cacc-string
  doc: docs/scenario-format.md
  quote: "15 s of `linear`'s 50 s, 40 s of `cacc-string`'s 100 s"
  expect: "40"
  run: '{platoon} run cacc-string --out {out}/r'
  match: 'Tracking \(after t_settle = ([0-9.]+) s'
- id: scenario-format-duration-cacc-string
  doc: docs/scenario-format.md
  quote: "15 s of `linear`'s 50 s, 40 s of `cacc-string`'s 100 s"
  expect: "100"
  run: '{platoon} run cacc-string --out {out}/r'
  json: "r/summary.json:duration"
  format: ".0f"
- id: scenario-format-divergence-bound-n
  doc: docs/scenario-format.md
  quote: "1000 up to N = 51)"
  expect: "51"
  note: the largest N of cacc-string-N whose divergence_bound is still 1000
  run: 'for n in 49 50 51 52 53; do echo "N $n $({platoon} show-config cacc-string-$n | grep divergence_bound)"; done'
  match: '(?m)^N (\d+)\s+divergence_bound: 1000$'
  reduce: last
- id: scenario-format-divergence-bound-value
  doc: docs/scenario-format.md
  quote: "1000 up to N = 51)"
  expect: "1000"
  run: 'for n in 49 50 51 52 53; do echo "N $n $({platoon} show-config cacc-string-$n | grep divergence_bound)"; done'
  match: '(?m)^N 51\s+divergence_bound: (\d+)$'
- id: scenario-format-random-edges
  doc: docs/scenario-format.md
  quote: "3,000 vehicles at the default 0.2 are 1.8·10⁶"
  expect: "1.8"
  note: the expected extra edges validation names, for 3,000 vehicles on a random topology
  run: |-
    python3 - <<'EOF' > {out}/big.yaml
    print('topology: {{kind: random}}')
    print('vehicles:')
    for i in range(3000):
        print('  - {{mass: 1800, c_r: 0.01, cda: 0.68, p0: [%d, 5.4], v0: [12, 0], p_hat0: [%d, 5.4], v_hat0: [12, 0], delta: [%d, 0]}}' % (50 - 10 * i, 50 - 10 * i, -10 * i))
    EOF
    {platoon} show-config {out}/big.yaml
  read: stderr
  exit: [2]
  match: 'extra_edge_probability: 0.2 draws N\(N-1\)p = (\d+) edges among 3000 vehicles'
  scale: 1e-6
  format: ".1f"
- id: scenario-format-random-edges-default
  doc: docs/scenario-format.md
  quote: "3,000 vehicles at the default 0.2 are 1.8·10⁶"
  expect: "0.2"
  run: |-
    python3 - <<'EOF' > {out}/big.yaml
    print('topology: {{kind: random}}')
    print('vehicles:')
    for i in range(3000):
        print('  - {{mass: 1800, c_r: 0.01, cda: 0.68, p0: [%d, 5.4], v0: [12, 0], p_hat0: [%d, 5.4], v_hat0: [12, 0], delta: [%d, 0]}}' % (50 - 10 * i, 50 - 10 * i, -10 * i))
    EOF
    {platoon} show-config {out}/big.yaml
  read: stderr
  exit: [2]
  match: 'extra_edge_probability: ([0-9.]+) draws N\(N-1\)p = \d+ edges among 3000 vehicles'

# ---- docs/extending.md ----------------------------------------------------------------------------
- id: extending-cacc-kp-range
  doc: docs/extending.md
  quote: "(`controller.cacc.k_p: must be in (0, 1000] 1/s^2, got 0`)"
  expect: "1000"
  run: '{platoon} show-config cacc-string --set controller.cacc.k_p=0'
  read: stderr
  exit: [2]
  match: 'controller\.cacc\.k_p: must be in \(0, (\d+)\] 1/s\^2, got 0'

# ---- docs/claims.md -----------------------------------------------------------------------------
- id: claims-c3-t-settle-default
  doc: docs/claims.md
  quote: "(t_settle = 15 s default)"
  expect: "15"
  run: '{platoon} verify linear --json {out}/v.json'
  match: 'from t_settle = ([0-9.]+) s'
  fast: true
- id: claims-c3-spacing-radius
  doc: docs/claims.md
  quote: "(defaults: spacing 0.5 m, lateral 0.1 m)"
  expect: "0.5"
  run: '{platoon} verify linear --json {out}/v.json'
  match: 'C3\s+AV\d+\s+ultimate \|longitudinal error\| \[m\]\s+\S+\s+\S+\s+(\S+)'
  reduce: max
  format: ".1f"
  fast: true
- id: claims-c3-lateral-radius
  doc: docs/claims.md
  quote: "(defaults: spacing 0.5 m, lateral 0.1 m)"
  expect: "0.1"
  run: '{platoon} verify linear --json {out}/v.json'
  match: 'C3\s+AV\d+\s+ultimate \|lateral error\| \[m\]\s+\S+\s+\S+\s+(\S+)'
  reduce: max
  format: ".1f"
  fast: true
- id: claims-c6-min-distance-default
  doc: docs/claims.md
  quote: "(default 5 m); spacing never reverses"
  expect: "5"
  run: '{platoon} verify linear --json {out}/v.json'
  match: 'C6\s+all\s+min pairwise distance \[m\]\s+\S+\s+\S+\s+(\S+)'
  fast: true
- id: claims-c3-trend-runs
  doc: docs/claims.md
  quote: "because it needs 6 more runs"
  expect: "6"
  note: the points C3-trend reports, one run each (s_sigma and s_D at 2, 1, 1/2 times)
  run: '{platoon} verify linear --trend --json {out}/v.json'
  match: '[0-9.]+ m at (s_\w+ = [0-9.]+) \('
  reduce: count
- id: claims-c7-frequency-omega-lowest
  doc: docs/claims.md
  quote: "(default 0.1, 0.2, 0.5, 1, 2, 5 rad/s; `--omegas` sets them)"
  expect: "0.1"
  run: '{platoon} verify cacc-string --frequency-sweep --json {out}/v.json'
  match: 'max \|Gamma\(j([0-9.]+)\)\| measured'
  reduce: min
- id: claims-c7-frequency-omega-highest
  doc: docs/claims.md
  quote: "(default 0.1, 0.2, 0.5, 1, 2, 5 rad/s; `--omegas` sets them)"
  expect: "5"
  run: '{platoon} verify cacc-string --frequency-sweep --json {out}/v.json'
  match: 'max \|Gamma\(j([0-9.]+)\)\| measured'
  reduce: max

# ---- docs/sweeps.md -----------------------------------------------------------------------------
- id: sweeps-throughput-cases
  doc: docs/sweeps.md
  quote: "`examples/sweeps/throughput.yaml`, 64 `linear` cases"
  expect: "64"
  run: '{platoon} sweep {repo}/examples/sweeps/throughput.yaml -j 2 -q --out {out}/s'
  json: "s/summary.json:cases"

# ---- docs/python.md ------------------------------------------------------------------------------
- id: python-linear-fingerprint
  doc: docs/python.md
  quote: "r.fingerprint # '31c7546af018a5a9', as `platoon run` prints it"
  expect: "31c7546af018a5a9"
  run: '{platoon} run linear --out {out}/r'
  match: 'fingerprint ([0-9a-f]{16})'
  fast: true
- id: python-tradeoff-cases
  doc: docs/python.md
  quote: "the 24-case random-topology sweep `examples/sweeps/tradeoff.yaml`"
  expect: "24"
  run: '{platoon} sweep {repo}/examples/sweeps/tradeoff.yaml -j 2 -q --out {out}/s'
  json: "s/summary.json:cases"

# docs/model.md §11: the chaotic self/continuous schedule, two runs 1e-12 m apart.
- id: model-chaos-first-trigger-difference
  doc: docs/model.md
  quote: "first moves a trigger time by more than 1 ns at t = 5.1 s"
  expect: "5.1"
  run: &chaos |-
    {platoon} run linear --out a -q > /dev/null
    {platoon} show-config linear | sed 's/p_hat0: \[48, 5.5\]/p_hat0: [48.000000000001, 5.5]/' > b.yaml
    {platoon} run b.yaml --out b -q > /dev/null
    python3 - <<'PY'
    import csv, json
    ea, eb = (list(csv.DictReader(open(d + "/events.csv"))) for d in "ab")
    first = next(x for x, y in zip(ea, eb) if abs(float(x["t"]) - float(y["t"])) > 1e-9 or x["vehicle"] != y["vehicle"])
    print("first", first["t"])
    sa, sb = (json.load(open(d + "/summary.json"))["vehicles"] for d in "ab")
    for x, y in zip(sa, sb):
        print("triggers", x["vehicle"], 100 * abs(y["triggers"] - x["triggers"]) / x["triggers"])
        print("rms", x["vehicle"], 100 * abs(y["rms_long_error"] / x["rms_long_error"] - 1))
    fa, fb = (list(csv.DictReader(open(d + "/formation.csv"))) for d in "ab")
    print("position", max(abs(float(x[k]) - float(y[k])) for x, y in zip(fa, fb) for k in x if k.startswith("p_")))
    PY
  match: '(?m)^first (\S+)$'
  format: ".1f"
- id: model-chaos-trigger-count-av4
  doc: docs/model.md
  quote: "it moves AV4's trigger count by 0.9 % (AV3's by 0.4 %, AV1's and AV2's not at all)"
  expect: "0.9"
  run: *chaos
  match: '(?m)^triggers AV4 (\S+)$'
  format: ".1f"
- id: model-chaos-trigger-count-av3
  doc: docs/model.md
  quote: "it moves AV4's trigger count by 0.9 % (AV3's by 0.4 %, AV1's and AV2's not at all)"
  expect: "0.4"
  run: *chaos
  match: '(?m)^triggers AV3 (\S+)$'
  format: ".1f"
- id: model-chaos-trigger-count-unmoved
  doc: docs/model.md
  quote: "it moves AV4's trigger count by 0.9 % (AV3's by 0.4 %, AV1's and AV2's not at all)"
  expect: "0"
  run: *chaos
  match: '(?m)^triggers AV[12] (\S+)$'
  reduce: max
  format: ".0f"
- id: model-chaos-positions
  doc: docs/model.md
  quote: "positions by up to 1.5 mm"
  expect: "1.5"
  run: *chaos
  match: '(?m)^position (\S+)$'
  scale: 1000
  format: ".1f"
- id: model-chaos-rms
  doc: docs/model.md
  quote: "RMS spacing errors by 0.03 %"
  expect: "0.03"
  run: *chaos
  match: '(?m)^rms AV\d+ (\S+)$'
  reduce: max
  format: ".2f"

# ---- docs/certification.md -------------------------------------------------------------------
- id: verify-certify-plad01-e1
  doc: docs/certification.md
  quote: "| e_1 (AV2) | −10.54 m | −26.8554 m |"
  expect: "−26.8554"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"certified_value": (\S+),\s*"claim": "bounds",\s*"detail": "BND30-e1 '
  format: ".4f"
  exit: [3]
  fast: true
- id: verify-certify-plad01-e1-run
  doc: docs/certification.md
  quote: "| e_1 (AV2) | −10.54 m | −26.8554 m |"
  expect: "−10.54"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"measured": (\S+),\s*"pass": \w+,\s*"quantity": "BND30-e1:'
  format: ".2f"
  exit: [3]
  fast: true
- id: verify-certify-plad01-e2
  doc: docs/certification.md
  quote: "| e_2 (AV3) | −3.426 m | −24.2435 m |"
  expect: "−24.2435"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"certified_value": (\S+),\s*"claim": "bounds",\s*"detail": "BND30-e2 '
  format: ".4f"
  exit: [3]
  fast: true
- id: verify-certify-plad01-e2-run
  doc: docs/certification.md
  quote: "| e_2 (AV3) | −3.426 m | −24.2435 m |"
  expect: "−3.426"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"measured": (\S+),\s*"pass": \w+,\s*"quantity": "BND30-e2:'
  format: ".3f"
  exit: [3]
  fast: true
- id: verify-certify-plad01-e3
  doc: docs/certification.md
  quote: "| e_3 (AV4) | −3.546 m | −9.4233 m |"
  expect: "−9.4233"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"certified_value": (\S+),\s*"claim": "bounds",\s*"detail": "BND30-e3 '
  format: ".4f"
  exit: [3]
  fast: true
- id: verify-certify-plad01-e3-run
  doc: docs/certification.md
  quote: "| e_3 (AV4) | −3.546 m | −9.4233 m |"
  expect: "−3.546"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"measured": (\S+),\s*"pass": \w+,\s*"quantity": "BND30-e3:'
  format: ".3f"
  exit: [3]
  fast: true
- id: verify-certify-plad01-c6
  doc: docs/certification.md
  quote: "| C6 min distance | 39.46 m | 23.1446 m |"
  expect: "23.1446"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"certified_value": (\S+),\s*"claim": "C6"'
  format: ".4f"
  exit: [3]
  fast: true
- id: verify-certify-plad01-c6-run
  doc: docs/certification.md
  quote: "| C6 min distance | 39.46 m | 23.1446 m |"
  expect: "39.46"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"claim": "C6",[^{}]*"measured": (\S+),'
  format: ".2f"
  exit: [3]
  fast: true
- id: verify-certify-lti-cacc-gap
  doc: docs/certification.md
  quote: "`certified only: gap AV1-AV2 >= −9.50, which may close`"
  expect: "−9.50"
  run: '{platoon} verify lti-cacc --set trigger.policy=continuous --set channel.delay=0 --certify --json v.json'
  read: v.json
  match: 'certified only: gap AV1-AV2 >= (\S+),'
  format: ".2f"
  fast: true
- id: verify-certify-lti-cacc-run
  doc: docs/certification.md
  quote: "The run's 18.5 m is not proved"
  expect: "18.5"
  run: '{platoon} verify lti-cacc --set trigger.policy=continuous --set channel.delay=0 --certify --json v.json'
  read: v.json
  match: '"claim": "C6",[^{}]*"measured": (\S+),'
  format: ".1f"
  fast: true
- id: certify-plad01-e1-certified
  doc: docs/certification.md
  quote: "| e_1 | −26.8543 m | 13.78 s | −26.8466 m (13.76 s) |"
  expect: "−26.8543"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.6.certified_lo"
  format: ".4f"
  fast: true
- id: certify-plad01-e1-certified-time
  doc: docs/certification.md
  quote: "| e_1 | −26.8543 m | 13.78 s | −26.8466 m (13.76 s) |"
  expect: "13.78"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.6.certified_lo_time"
  format: ".2f"
  fast: true
- id: certify-plad01-e1-attained
  doc: docs/certification.md
  quote: "| e_1 | −26.8543 m | 13.78 s | −26.8466 m (13.76 s) |"
  expect: "−26.8466"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.6.attained_lo"
  format: ".4f"
  fast: true
- id: certify-plad01-e1-attained-time
  doc: docs/certification.md
  quote: "| e_1 | −26.8543 m | 13.78 s | −26.8466 m (13.76 s) |"
  expect: "13.76"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.6.attained_lo_time"
  format: ".2f"
  fast: true
- id: certify-plad01-e1-margin
  doc: docs/certification.md
  quote: "BND30 with margins 3.146 m (e_1), 5.763 m and 20.584 m"
  expect: "3.146"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.6.margin"
  format: ".3f"
  fast: true
- id: certify-plad01-e1-fine
  doc: docs/certification.md
  quote: "| −26.8484 m, 1.8 mm |"
  expect: "−26.8484"
  run: "sed 's/^step: 0.02/step: 0.01/' {repo}/examples/certify/arch-plad01.yaml > s.yaml && {platoon} certify s.yaml --json c.json"
  json: "c.json:bounds.6.certified_lo"
  format: ".4f"
- id: certify-plad01-e2-certified
  doc: docs/certification.md
  quote: "| e_2 | −24.2366 m | 10.24 s | −24.2289 m (10.26 s) |"
  expect: "−24.2366"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.7.certified_lo"
  format: ".4f"
  fast: true
- id: certify-plad01-e2-certified-time
  doc: docs/certification.md
  quote: "| e_2 | −24.2366 m | 10.24 s | −24.2289 m (10.26 s) |"
  expect: "10.24"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.7.certified_lo_time"
  format: ".2f"
  fast: true
- id: certify-plad01-e2-attained
  doc: docs/certification.md
  quote: "| e_2 | −24.2366 m | 10.24 s | −24.2289 m (10.26 s) |"
  expect: "−24.2289"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.7.attained_lo"
  format: ".4f"
  fast: true
- id: certify-plad01-e2-attained-time
  doc: docs/certification.md
  quote: "| e_2 | −24.2366 m | 10.24 s | −24.2289 m (10.26 s) |"
  expect: "10.26"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.7.attained_lo_time"
  format: ".2f"
  fast: true
- id: certify-plad01-e2-margin
  doc: docs/certification.md
  quote: "BND30 with margins 3.146 m (e_1), 5.763 m and 20.584 m"
  expect: "5.763"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.7.margin"
  format: ".3f"
  fast: true
- id: certify-plad01-e2-fine
  doc: docs/certification.md
  quote: "| −24.2309 m, 1.7 mm |"
  expect: "−24.2309"
  run: "sed 's/^step: 0.02/step: 0.01/' {repo}/examples/certify/arch-plad01.yaml > s.yaml && {platoon} certify s.yaml --json c.json"
  json: "c.json:bounds.7.certified_lo"
  format: ".4f"
- id: certify-plad01-e3-certified
  doc: docs/certification.md
  quote: "| e_3 | −9.4164 m | 19.02 s | −9.4097 m (19.02 s) |"
  expect: "−9.4164"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.8.certified_lo"
  format: ".4f"
  fast: true
- id: certify-plad01-e3-certified-time
  doc: docs/certification.md
  quote: "| e_3 | −9.4164 m | 19.02 s | −9.4097 m (19.02 s) |"
  expect: "19.02"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.8.certified_lo_time"
  format: ".2f"
  fast: true
- id: certify-plad01-e3-attained
  doc: docs/certification.md
  quote: "| e_3 | −9.4164 m | 19.02 s | −9.4097 m (19.02 s) |"
  expect: "−9.4097"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.8.attained_lo"
  format: ".4f"
  fast: true
- id: certify-plad01-e3-attained-time
  doc: docs/certification.md
  quote: "| e_3 | −9.4164 m | 19.02 s | −9.4097 m (19.02 s) |"
  expect: "19.02"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.8.attained_lo_time"
  format: ".2f"
  fast: true
- id: certify-plad01-e3-margin
  doc: docs/certification.md
  quote: "BND30 with margins 3.146 m (e_1), 5.763 m and 20.584 m"
  expect: "20.584"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.8.margin"
  format: ".3f"
  fast: true
- id: certify-plad01-e3-fine
  doc: docs/certification.md
  quote: "| −9.4112 m, 1.4 mm |"
  expect: "−9.4112"
  run: "sed 's/^step: 0.02/step: 0.01/' {repo}/examples/certify/arch-plad01.yaml > s.yaml && {platoon} certify s.yaml --json c.json"
  json: "c.json:bounds.8.certified_lo"
  format: ".4f"
- id: certify-readme-e1
  doc: README.md
  quote: "e_1 ≥ −26.854 m against −26.847 m reached"
  expect: "−26.854"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.6.certified_lo"
  format: ".3f"
  fast: true
- id: certify-readme-e1-attained
  doc: README.md
  quote: "e_1 ≥ −26.854 m against −26.847 m reached"
  expect: "−26.847"
  run: '{platoon} certify {repo}/examples/certify/arch-plad01.yaml --json c.json'
  json: "c.json:bounds.6.attained_lo"
  format: ".3f"
  fast: true
- id: certify-tabuada-tau
  doc: docs/certification.md
  quote: "τ ≥ 0.02839586 s, measured minimum"
  expect: "0.02839586"
  run: '{platoon} verify {repo}/examples/benchmarks/tabuada2007.yaml --json {out}/v.json'
  match: 'certified: ln\(a\(1\+sigma\)/\(a\+b sigma\)\)/\(a-b\) >= ([0-9.]+) s'
  fast: true
- id: certify-tabuada-tau-external
  doc: docs/benchmarks-external.md
  quote: "certified: τ ≥ 0.02839586 s proved"
  expect: "0.02839586"
  run: '{platoon} verify {repo}/examples/benchmarks/tabuada2007.yaml --json {out}/v.json'
  match: 'certified: ln\(a\(1\+sigma\)/\(a\+b sigma\)\)/\(a-b\) >= ([0-9.]+) s'
  fast: true
- id: certify-cacc-chain-width
  doc: docs/certification.md
  quote: "certified within ±0.70 mm"
  expect: "0.70"
  run: "{platoon} certify {repo}/examples/certify/cacc-chain-8.yaml --json c.json"
  json: "c.json:bounds.*.certified_hi"
  reduce: max
  scale: 1000
  format: ".2f"

# ---- docs/certification.md, "A certified minimum inter-event time": event on a linear loop ---
- id: event-certified-av1-bound
  doc: docs/certification.md
  quote: "| AV1 | 10 T = 0.010 s | 5.1014 | 0.2346 | 0.023 s | 0.01703 s |"
  expect: "10"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV1: bound = (\d+) T'
  exit: [3]
  fast: true
- id: event-certified-av1-d
  doc: docs/certification.md
  quote: "| AV1 | 10 T = 0.010 s | 5.1014 | 0.2346 | 0.023 s | 0.01703 s |"
  expect: "5.1014"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV1: bound = .*?<= ([0-9.]+) over the reachable set'
  exit: [3]
  fast: true
- id: event-certified-av1-e
  doc: docs/certification.md
  quote: "| AV1 | 10 T = 0.010 s | 5.1014 | 0.2346 | 0.023 s | 0.01703 s |"
  expect: "0.2346"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV1: bound = .*?\|e\| <= ([0-9.]+) \(closed'
  exit: [3]
  fast: true
- id: event-certified-av1-measured
  doc: docs/certification.md
  quote: "| AV1 | 10 T = 0.010 s | 5.1014 | 0.2346 | 0.023 s | 0.01703 s |"
  expect: "0.023"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1\s+AV1\s+min inter-event time \[s\]\s+cert\.\s+(\S+)'
  format: ".3f"
  exit: [3]
  fast: true
- id: event-certified-av1-tau-proof
  doc: docs/certification.md
  quote: "| AV1 | 10 T = 0.010 s | 5.1014 | 0.2346 | 0.023 s | 0.01703 s |"
  expect: "0.01703"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV1: .*?tau_proof = ([0-9.]+) s'
  format: ".5f"
  exit: [3]
  fast: true
- id: event-certified-av2-bound
  doc: docs/certification.md
  quote: "| AV2 | 15 T = 0.015 s | 3.41096 | 0.2294 | 0.045 s | 0.03879 s |"
  expect: "15"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV2: bound = (\d+) T'
  exit: [3]
  fast: true
- id: event-certified-av2-d
  doc: docs/certification.md
  quote: "| AV2 | 15 T = 0.015 s | 3.41096 | 0.2294 | 0.045 s | 0.03879 s |"
  expect: "3.41096"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV2: bound = .*?<= ([0-9.]+) over the reachable set'
  exit: [3]
  fast: true
- id: event-certified-av2-e
  doc: docs/certification.md
  quote: "| AV2 | 15 T = 0.015 s | 3.41096 | 0.2294 | 0.045 s | 0.03879 s |"
  expect: "0.2294"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV2: bound = .*?\|e\| <= ([0-9.]+) \(closed'
  exit: [3]
  fast: true
- id: event-certified-av2-measured
  doc: docs/certification.md
  quote: "| AV2 | 15 T = 0.015 s | 3.41096 | 0.2294 | 0.045 s | 0.03879 s |"
  expect: "0.045"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1\s+AV2\s+min inter-event time \[s\]\s+cert\.\s+(\S+)'
  format: ".3f"
  exit: [3]
  fast: true
- id: event-certified-av2-tau-proof
  doc: docs/certification.md
  quote: "| AV2 | 15 T = 0.015 s | 3.41096 | 0.2294 | 0.045 s | 0.03879 s |"
  expect: "0.03879"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV2: .*?tau_proof = ([0-9.]+) s'
  format: ".5f"
  exit: [3]
  fast: true
- id: event-certified-av3-bound
  doc: docs/certification.md
  quote: "| AV3 | 13 T = 0.013 s | 3.93409 | 0.2378 | 0.055 s | 0.01873 s |"
  expect: "13"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV3: bound = (\d+) T'
  exit: [3]
  fast: true
- id: event-certified-av3-d
  doc: docs/certification.md
  quote: "| AV3 | 13 T = 0.013 s | 3.93409 | 0.2378 | 0.055 s | 0.01873 s |"
  expect: "3.93409"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV3: bound = .*?<= ([0-9.]+) over the reachable set'
  exit: [3]
  fast: true
- id: event-certified-av3-e
  doc: docs/certification.md
  quote: "| AV3 | 13 T = 0.013 s | 3.93409 | 0.2378 | 0.055 s | 0.01873 s |"
  expect: "0.2378"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV3: bound = .*?\|e\| <= ([0-9.]+) \(closed'
  exit: [3]
  fast: true
- id: event-certified-av3-measured
  doc: docs/certification.md
  quote: "| AV3 | 13 T = 0.013 s | 3.93409 | 0.2378 | 0.055 s | 0.01873 s |"
  expect: "0.055"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1\s+AV3\s+min inter-event time \[s\]\s+cert\.\s+(\S+)'
  format: ".3f"
  exit: [3]
  fast: true
- id: event-certified-av3-tau-proof
  doc: docs/certification.md
  quote: "| AV3 | 13 T = 0.013 s | 3.93409 | 0.2378 | 0.055 s | 0.01873 s |"
  expect: "0.01873"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C1 AV3: .*?tau_proof = ([0-9.]+) s'
  format: ".5f"
  exit: [3]
  fast: true
- id: event-certified-c7-av3
  doc: docs/certification.md
  quote: "failing at AV3 (ℓ2 gain 1.052 under the holds)"
  expect: "1.052"
  run: "{platoon} verify {repo}/examples/certify/event-lti.yaml --certify --json {out}/v.json"
  match: 'C7\s+AV3\s+l2 gain \S+ / \S+\s+FAIL\s+(\S+)'
  exit: [3]
  fast: true

# ---- docs/certification.md: the 1,000 random linear loops under event (about 15 min: not fast) --
- id: event-certified-sweep-failing
  doc: docs/certification.md
  quote: "- 0 of 1000 cases failing: C1 is certified in all 1000"
  expect: "0"
  run: "{platoon} sweep {repo}/examples/sweeps/event-certified.yaml --out {out}/s -q"
  json: "s/summary.json:failing_cases"
- id: event-certified-sweep-certified
  doc: docs/certification.md
  quote: "- 0 of 1000 cases failing: C1 is certified in all 1000"
  expect: "1000"
  run: "{platoon} sweep {repo}/examples/sweeps/event-certified.yaml --out {out}/s -q"
  json: "s/summary.json:claims.C1.certified_cases"
- id: event-certified-sweep-tight-min
  doc: docs/certification.md
  quote: "its tightest vehicle: min 1,"
  expect: "1"
  run: "{platoon} sweep {repo}/examples/sweeps/event-certified.yaml --out {out}/s -q"
  json: "s/summary.json:inter_event_tightness.min"
- id: event-certified-sweep-tight-median
  doc: docs/certification.md
  quote: "median 1.667, 95 % 4.333, max 14"
  expect: "1.667"
  run: "{platoon} sweep {repo}/examples/sweeps/event-certified.yaml --out {out}/s -q"
  json: "s/summary.json:inter_event_tightness.median"
  format: ".3f"
- id: event-certified-sweep-tight-p95
  doc: docs/certification.md
  quote: "median 1.667, 95 % 4.333, max 14"
  expect: "4.333"
  run: "{platoon} sweep {repo}/examples/sweeps/event-certified.yaml --out {out}/s -q"
  json: "s/summary.json:inter_event_tightness.p95"
  format: ".3f"
- id: event-certified-sweep-tight-max
  doc: docs/certification.md
  quote: "median 1.667, 95 % 4.333, max 14"
  expect: "14"
  run: "{platoon} sweep {repo}/examples/sweeps/event-certified.yaml --out {out}/s -q"
  json: "s/summary.json:inter_event_tightness.max"
- id: verify-certify-plad01-c3-av2
  doc: docs/claims.md
  quote: "AV2's is only\ncertified below 26.8554 m"
  expect: "26.8554"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  match: 'C3 AV2: .*?certified only <= ([0-9.]+)'
  exit: [3]
  fast: true
- id: verify-certify-plad01-c3-av2-cert
  doc: docs/certification.md
  quote: "On PLAD01 that is 26.8554 m at AV2"
  expect: "26.8554"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  match: 'C3 AV2: .*?certified only <= ([0-9.]+)'
  exit: [3]
  fast: true
- id: verify-certify-plad01-c3-av1
  doc: docs/claims.md
  quote: "AV1's error is certified within 0.363311 m"
  expect: "0.363311"
  run: '{platoon} verify {repo}/examples/benchmarks/arch-plad01.yaml --set trigger.policy=continuous --set controller.lti.timeout=0 --certify --json v.json'
  read: v.json
  match: '"certified_value": (\S+),\s*"claim": "C3",\s*"detail": "[^"]*",\s*"kind": "certified"'
  format: ".6f"
  exit: [3]
  fast: true
