cases: 2
---
cases: 3
