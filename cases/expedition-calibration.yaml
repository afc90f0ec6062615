# Calibration file: the dolly rollover test of a 1998 Ford Expedition in
# Funk, "Trajectory Model of Occupants Ejected in Rollover Crashes", Table 2.
# `ejreport calibrate cases/expedition-calibration.yaml` recomputes the
# sliding friction (eqs. 22 to 25) and the launch radius (eqs. 11, 12) of
# each ejected ATD and shows them next to the published values.
#
# Inputs are Table 2's rounded values. Positions are measured from the trip
# point (the end of the initial tire marks). Portal angles are the paper's
# nominal ones: 130 deg leading side (roof rail), 35 deg trailing side.
#
# Launch heights: Table 2 does not list them. Each is derived as the height
# for which eq. 22 returns Table 2's equivalent maximum height with Table 2's
# time in air, z = t_air sqrt(2 g h_max) - g t_air^2 / 2 (g = 32.2 ft/s^2),
# rounded to 0.01 ft. For example 1L: 1.62 s * sqrt(2 * 32.2 * 14) ft/s
# - 32.2 * 1.62^2 / 2 ft = 6.39 ft.
#
# 1R has two roll rates in Table 2: 525 deg/s at the estimated ejection time,
# and the revised 615 deg/s of the plateau just before it, which the paper
# found more plausible (55 in "seemed unrealistically high"). They are two
# entries, `1R` and `1R-revised`, identical but for the roll rate and the
# published radius; `1R` is left out of the summaries so that 1R counts once.
#
# Known differences from the published values with these rounded inputs
# (the output marks them with *): 1L's friction recomputes to 0.64 (published
# 0.56; a 56 ft slide would give 0.56) and 3L's launch radius to 52.9 in
# (published 48 in). 1L's radius recomputes to 53.5 in (published 52 in),
# within 2 in, but the measured launch velocity points 9.5 deg from the
# nominal release angle.
#
# Summaries: the paper averaged the friction over 1L, 1R and 2R only, as
# 3L and 3R were rolled over by the vehicle before coming to rest; its
# launch radii "ranged from 41 - 52 in" over all five ATDs (1R revised).
title: 1998 Ford Expedition dolly rollover test, Table 2
units: us
gravity: 32.2 ft/s^2          # the paper's value

calibration:
  - id: 1L
    side: leading
    vehicle_x: 50 ft
    vehicle_speed: 22 mph
    roll: 1.76
    roll_rate: 467 deg/s
    launch_height: 6.39 ft      # derived from h_max 14 ft, t_air 1.62 s (eq. 22)
    time_in_air: 1.62 s
    throw: 100 ft
    slide: 44 ft
    launch: up
    published: {max_height: 14 ft, launch_speed: 45 mph, launch_angle: 19 deg, landing_speed: 47 mph, landing_angle: 26 deg, slide_friction: 0.56, launch_radius: 52 in, rest_position: 191 ft}

  - id: 3L
    side: leading
    vehicle_x: 55 ft
    vehicle_speed: 20 mph
    roll: 1.97
    roll_rate: 441 deg/s
    launch_height: 5.16 ft      # derived from h_max 10 ft, t_air 0.24 s (eq. 22)
    time_in_air: 0.24 s
    throw: 14 ft
    slide: 20 ft
    launch: down
    exclude_from_summary:
      slide_friction: rolled over by the vehicle before coming to rest (the paper leaves its friction out)
    published: {max_height: 10 ft, launch_speed: 42 mph, launch_angle: -16 deg, landing_speed: 44 mph, landing_angle: 23 deg, slide_friction: 0.95, launch_radius: 48 in, rest_position: 91 ft}

  - id: 1R
    side: trailing
    vehicle_x: 26 ft
    vehicle_speed: 28 mph
    roll: 0.91
    roll_rate: 525 deg/s        # at the estimated ejection time
    launch_height: 2.85 ft      # derived from h_max 31 ft, t_air 2.71 s (eq. 22)
    time_in_air: 2.71 s
    throw: 117 ft
    slide: 4 ft
    launch: up
    exclude_from_summary: superseded by 1R-revised (the paper found 55 in unrealistically high)
    published: {max_height: 31 ft, launch_speed: 41 mph, launch_angle: 45 deg, landing_speed: 42 mph, landing_angle: 46 deg, slide_friction: 0.67, launch_radius: 55 in, rest_position: 143 ft}

  - id: 1R-revised
    side: trailing
    vehicle_x: 26 ft
    vehicle_speed: 28 mph
    roll: 0.91
    roll_rate: 615 deg/s        # Table 2 "Revised for 1R": the plateau just before ejection
    launch_height: 2.85 ft      # derived from h_max 31 ft, t_air 2.71 s (eq. 22)
    time_in_air: 2.71 s
    throw: 117 ft
    slide: 4 ft
    launch: up
    published: {max_height: 31 ft, launch_speed: 41 mph, launch_angle: 45 deg, landing_speed: 42 mph, landing_angle: 46 deg, slide_friction: 0.67, launch_radius: 48 in, rest_position: 143 ft}

  - id: 2R
    side: trailing
    vehicle_x: 55 ft
    vehicle_speed: 20 mph
    roll: 1.98
    roll_rate: 440 deg/s
    launch_height: 5.48 ft      # derived from h_max 14 ft, t_air 1.66 s (eq. 22)
    time_in_air: 1.66 s
    throw: 77 ft
    slide: 13 ft
    launch: up
    published: {max_height: 14 ft, launch_speed: 36 mph, launch_angle: 27 deg, landing_speed: 38 mph, landing_angle: 33 deg, slide_friction: 0.73, launch_radius: 46 in, rest_position: 142 ft}

  - id: 3R
    side: trailing
    vehicle_x: 37 ft
    vehicle_speed: 28 mph
    roll: 1.27
    roll_rate: 510 deg/s
    launch_height: 5.94 ft      # derived from h_max 12 ft, t_air 0.25 s (eq. 22)
    time_in_air: 0.25 s
    throw: 16 ft
    slide: 11 ft
    launch: down
    exclude_from_summary:
      slide_friction: rolled over by the vehicle before coming to rest (the paper leaves its friction out)
    published: {max_height: 12 ft, launch_speed: 46 mph, launch_angle: -17 deg, landing_speed: 48 mph, landing_angle: 24 deg, slide_friction: 1.24, launch_radius: 41 in, rest_position: 66 ft}
