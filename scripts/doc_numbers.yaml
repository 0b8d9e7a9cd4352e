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
