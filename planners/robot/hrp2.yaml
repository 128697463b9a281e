# HRP-2-like lower body and the gait parameters of the half-step walking pattern generator.
# Units: metres, degrees, kilograms, seconds. Every value carries its provenance in a comment:
#   published  - a documented HRP-2 figure (source named)
#   assumed    - our choice, of HRP-2's order of magnitude; not a measured HRP-2 value
name: HRP-2-like lower body

legs:
  hip_offset_y: 0.06      # waist origin -> hip joint centre, lateral. assumed (HRP-2 model order, 6 cm)
  hip_offset_z: 0.0       # waist origin -> hip joint centre, vertical. assumed
  thigh_length: 0.30      # hip -> knee. published (Kaneko et al. 2004, HRP-2: 300 mm)
  shin_length: 0.30       # knee -> ankle. published (Kaneko et al. 2004, HRP-2: 300 mm)
  ankle_height: 0.105     # ankle joint -> sole. assumed (HRP-2 model order, 10.5 cm)
  foot_length: 0.24       # sole size. assumed (HRP-2 order: 24 cm x 14 cm)
  foot_width: 0.14        # assumed

# Joint order of one leg (q0..q5 right leg, q6..q11 left leg): hip yaw, hip roll, hip pitch,
# knee pitch, ankle pitch, ankle roll. Limits of the LEFT leg in degrees; the right leg's are
# mirrored (roll and yaw negated and swapped). All limits: assumed (of the order of the OpenHRP
# HRP-2 model's; not checked against the real robot).
joints:
  - {name: hip_yaw,     lower: -30,  upper: 45}
  - {name: hip_roll,    lower: -20,  upper: 35}
  - {name: hip_pitch,   lower: -125, upper: 42}
  - {name: knee,        lower: -2,   upper: 150}
  - {name: ankle_pitch, lower: -75,  upper: 42}
  - {name: ankle_roll,  lower: -35,  upper: 20}

# Point masses for the multibody ZMP. HRP-2 weighs 58 kg (published, Kaneko et al. 2004); the
# split below is assumed. "com" is the centre of mass in the link's frame (waist frame for the
# waist; frame at the link's proximal joint, z down the link, for thigh and shin; sole frame for
# the foot).
masses:
  waist: {mass: 36.0, com: [0.0, 0.0, 0.30]}   # waist + lumped upper body. assumed
  thigh: {mass: 5.5,  com: [0.0, 0.0, -0.12]}  # assumed
  shin:  {mass: 2.5,  com: [0.0, 0.0, -0.12]}  # assumed
  foot:  {mass: 1.5,  com: [0.01, 0.0, 0.05]}  # assumed

# Collision shapes (all assumed). Capsules run along the link from `from` to `to` (distances
# down the link from its proximal joint); boxes are centred at `centre` in the link's frame.
collision:
  waist: {box: [0.20, 0.26, 0.16], centre: [0.0, 0.0, 0.12]}
  thigh: {capsule_radius: 0.045, from: 0.09, to: 0.26}
  shin:  {capsule_radius: 0.040, from: 0.05, to: 0.25}
  foot:  {box: [0.24, 0.14, 0.06], centre: [0.01, 0.0, 0.03]}

# Gait parameters of the half-step generator (Ch. 4.2). All assumed unless stated.
# Timing, with the pendulum's time constant 1/w = sqrt(z_c/g) = 0.286 s in view: a half-step is
# [0, t1] still, [t1, t2] the ZMP shift (the whole CoM motion, at rest at both ends), [t2, T]
# the swing (upward; the time reverse downward), t2 = T - t1. The ZMP of a rest-to-rest shift
# of duration tau must leave the segment between the feet by 0.53 of its length for
# tau = 3.5/w = 1.0 s, 0.35 for tau = 4.2/w = 1.2 s (ours), 0.87 for 0.8 s (planners/wpg/lipm.hpp):
# with feet 0.19-0.25 m apart, 0.35 puts it 3.3-4.4 cm beyond the support foot's centre, inside
# the 7 cm half-width of the sole with the 1 cm margin below; 1.0 s leaves 0.4 cm and shorter
# shifts put it off the sole. The swing t1 = 0.6 s: the foot rises to h_clear in 0.15 s, travels
# for 0.45 s. Measured costs (raw and smoothed durations, transitions kept, ZMP margins) of other
# choices: docs/wpg.md, "The gait".
gait:
  waist_height: 0.62      # waist origin above the ground. assumed (HRP-2 half-sitting order; lowered
                          # from 0.6487: at rest the feet land with the CoM above the other foot)
  z_c: 0.80               # CoM height of the linear inverted pendulum. assumed (HRP-2: ~0.8 m)
  g: 9.81                 # m/s^2
  T: 2.4                  # half-step duration. assumed (see above)
  t1: 0.6                 # end of the first phase; t2 = T - t1 (§4.2.1). assumed (see above)
  via_y: 0.19             # |SF_y(T)|: lateral foot distance at the via-point postures. assumed
  via_z: 0.10             # SF_z(T): swing foot height at the via-point postures, the default. assumed
  swing_heights: [0.10, 0.15, 0.20]  # the via-point heights a swing may take (§4.2.1: SF_z(T) is one of the
                          # five parameters of a half-step), chosen per step by the planners: 0.20 m clears
                          # a 10 cm cable or an 8 cm bar lying on the floor with the swept volumes' margin. assumed
  knee_min_deg: 20        # long steps: the waist comes down during a swing so that the leg reaching furthest
                          # (landing foot at touch-down, rear foot at lift-off) keeps its knee bent this much
  max_waist_drop: 0.10    # ... by at most this much (§6.7.3: "small variations of the CoM height during the
                          # steps"); it moves only while the CoM rests horizontally. assumed
  h_clear: 0.05           # the swing foot moves horizontally only this high or higher. assumed
  rise_fraction: 0.5      # the swing foot rises to via_z over this share of the swing. assumed
  min_zmp_shift_gap: 0.8  # least time between two ZMP shifts under smoothing (Fig. 5.7): the single
                          # support of a smoothed step, which bounds the swing foot's speed. assumed
  zmp_margin: 0.01        # the ZMP stays this far inside the support polygon. assumed
  max_swing_speed: 2.0    # bound on the swing foot speed under smoothing (m/s). assumed
  sample_dt: 0.005        # sampling step of trajectories (5 ms, §5.1.1 "discretized")

# The continuous planner of Ch. 6 (planners/continuous, docs/continuous.md): Φ, the two-level
# hybrid bounding box of §6.7 and the ∩-shaped raw steps. The box sizes are measured from the
# bodies above over sampled raw steps (`footlab plan continuous-model`) and recorded here, rounded
# up with 1-2 cm to spare; a test re-measures them.
continuous:
  h_m: 0.18               # highest obstacle stepped over. §6.7 takes 20 cm for HRP-2; for this robot the ∩ raw step
  # that rises to 0.205 m before moving horizontally fails the 3° joint margin (rear foot lifted flat: ankle pitch) on
  # steps longer than 0.13 m (r > 0.24 fails); rising to 0.185 m admits r = 0.26 (strides of 0.33 m; at 0.195 m the
  # joint margin fails by 0.06°), to 0.155 m r = 0.28. The room's 18 cm footstool stays at h_m. assumed
  phi: {r: 0.26, h: 0.20, delta_max: 0.25, yaw_tolerance_deg: 7}  # chosen by sampling admitted pairs
  # (f_sigma >= 0 with both gaits, 1000 pairs): r = 0.27 fails the raw gait's 3° joint margin (rear foot lifted);
  # delta_max 0.5 widens the upper box by 4 cm; r = 0.22-0.24 with 10° (feet 20° apart) fail self-collision
  raw_step: {via_z: 0.185, clearance: 0.0, T: 3.0, t1: 0.9}   # ∩ swing: via-point height, clearance over h_m,
  # half-steps: a 1.2 s ZMP shift as the robot's gait (T - 2 t1; shorter moves the ZMP off the sole), a 0.9 s
  # swing. assumed
  beyond_phi_reach: {x_max: 0.20, lateral_min: 0.16, lateral_max: 0.28, yaw_max_deg: 20}  # phase 2 evaluates steps
  # beyond Φ only in this box (a filter, f_sigma decides): the raw gait (`wpg step`, straight steps) passes
  # x <= 0.18 (lateral 0.24), lateral 0.17-0.26 (x = 0), and fails x = 0.20 and lateral 0.16 and 0.28. assumed
  margins: {planning: 0.03, construction: 0.01}   # §6.7.2: planning margin > construction margin. assumed
  upper_body: {length: 0.355, width: 0.621}  # HRP-2 depth x width. published (Kaneko et al. 2004: 355 x 621 mm)
  lower_box: {length: 0.26, width: 0.18, centre_x: 0.01}              # measured up to 0.243 x 0.166, centre 0.011
  upper_box: {length: 0.69, width: 0.99, centre_x: 0.03, top: 1.539}  # measured up to 0.667 x 0.975, centre 0.031 (1000 pairs);
  # top: HRP-2's height, published (1539 mm)

# The rigid-body simulation (planners/simulation, docs/simulation.md; DART 6.12). The links, masses,
# centres of mass and collision shapes are the ones above; what a multibody model needs beyond
# them is assumed here. Inertias: principal moments (kg m^2) about the link's centre of mass, along
# the link frame's axes, of a uniform solid of the link's mass: the waist and upper body a box
# 0.30 x 0.40 x 0.60 m, the thigh a cylinder of radius 0.05 m and length 0.30 m, the shin one of
# 0.045 m and 0.30 m, the foot its collision box. The hip yaw joint and the hip roll-pitch pair need
# a link between them: hip_link, 0.1 kg at the hip centre (the model weighs 58.2 kg). Torque limits
# per joint (N m, both signs; of the order of HRP-2's joint drives, not published values). The
# joints are position-controlled as HRP-2's are (high-gain servos): each is a velocity servo that
# DART's constraint solver holds with the contacts, within its torque limit, commanded
# dq_ref + servo_bandwidth (q_ref - q), at control_rate (Hz) with the physics step 1/control_rate.
# All assumed.
simulation:
  inertia:
    waist: [1.56, 1.35, 0.75]
    thigh: [0.0447, 0.0447, 0.0069]
    shin:  [0.0200, 0.0200, 0.0025]
    foot:  [0.0029, 0.0077, 0.0097]
  hip_link: {mass: 0.1, inertia: [0.0001, 0.0001, 0.0001]}
  # hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll (the joint order above)
  torque_limit: [100, 200, 200, 300, 200, 150]
  servo_bandwidth: 50   # 1/s: a position error decays in 20 ms
  control_rate: 1000
  settle_time: 0.2   # s: the first posture held before the motion starts, for the contacts to settle
  hold_time: 1.0     # s: the last posture held after the motion ends (does the robot end standing?)
  # The compliant soles (compliant_sole.hpp, docs/simulation.md): a massless rubber layer under
  # each sole, a grid of unilateral spring-dampers across the sole's face (edges included) that
  # carry the foot on the floor, and a stick-slip friction spring capped by Coulomb's law. All
  # assumed. stiffness: normal, for the whole sole (N/m): 3e7 compresses the layer by 19 um under
  # the robot's weight and gives it 5.2e4 N m/rad in roll and 1.5e5 in pitch (k sum w y^2, k sum w x^2
  # over the grid), E A / t of a 5 mm rubber layer of E = 4.5 MPa free to bulge (bonded, it would be
  # stiffer by its shape factor); damping: 0.3 of critical for
  # the whole robot on one sole (2 0.3 sqrt(k 58 kg)); the friction spring: 1.3 mm at mu N of the
  # whole weight. The forces are explicit: stable for k dt^2 / m + 2 c dt / m < 4 with m the mass
  # a sole carries (1.4 at 58 kg; 1e8 N/m or 1.0 of critical damping is not). The walks' results
  # against the stiffness: docs/simulation.md.
  sole:
    thickness: 0.005   # m: the bottom of the foot's box; the rest is rigid (DART's contacts)
    stiffness: 3.0e7
    damping: 25000
    tangential_stiffness: 3.0e5
    tangential_damping: 2500
    grid: [9, 7]
  # The stabilizer (planners/simulation/stabilizer.hpp, docs/simulation.md): ankle damping control
  # as HRP-2's stabilizer has it (Kajita et al. 2010). Each ankle's pitch and roll references are
  # corrected by d(dq)/dt = tau / D(f_z) - dq / relax_time, tau the floor's moment on the foot about
  # its desired centre of pressure: desired_zmp (multibody: that of the planned motion's point
  # masses; planned: TRAJ.csv's) shared by the feet the plan has on the floor, at least cop_margin
  # inside the sole's outline. D(f_z) = D min(f_z, W) / W with W the robot's weight, at least
  # D light_load / W. All assumed. ankle_*_damping (N m s/rad): the sole's tilt stiffness over it
  # is the correction's bandwidth (pitch 1.5e5 / 2500 = 60 /s, roll 5.2e4 / 1500 = 35 /s, those of
  # the robot's rocking on the layer: a damper in series with the layer's spring damps that
  # rocking most near them).
  stabilizer:
    desired_zmp: multibody
    ankle_pitch_damping: 2500
    ankle_roll_damping: 1500
    relax_time: 0.2     # s: with it the correction's steady stiffness D / relax_time, 12500 (pitch), 7500 (roll) N m/rad
    light_load: 50      # N: 9 % of the weight (the loop's rate k dt / D(f_z) stays below 1 at 1 kHz)
    cop_margin: 0.02    # m
