scene: 1
---
scene: 1
