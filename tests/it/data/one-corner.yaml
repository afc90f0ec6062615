# The golden-file case small enough to review in full: the paper's vehicle
# (Table 1) with one drag factor and occupant 1L of the validation test with
# one launch radius and one friction, so one corner and a handful of roots.
title: One corner of the validation case
date: 2007-04-16
units: us
vehicle:
  roll_distance: 106 ft
  rolls: 4
  drag_factor: 0.4
occupants:
  - id: 1L
    side: leading
    launch_radius: 51 in
    slide_friction: 0.6
    rest_position: 191 ft
