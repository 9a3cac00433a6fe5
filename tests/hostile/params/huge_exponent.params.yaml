talker:
  ros__parameters:
    period: 1e999
