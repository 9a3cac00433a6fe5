# A costmap grid of 2e6 x 2e6 cells (4e12): refused before anything is allocated
# (it was "failed to start: std::bad_alloc" with no key named).
components:
  - type: costmap_builder
    parameters: [{use_static_map: false, width: 1.0e4, height: 1.0e4, resolution: 0.005}]
