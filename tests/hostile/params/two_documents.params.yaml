talker:
  ros__parameters: {period: 1.0}
---
talker:
  ros__parameters: {period: 2.0}
