talker:
  ros__parameters:
    ? [a, b]
    : 1
