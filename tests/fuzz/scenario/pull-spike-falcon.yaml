# The pull-spike scene driven by a Falcon: replay the sample session with
#   glasssim replay scenarios/falcon/pull-spike-session.csv --scenario scenarios/falcon/pull-spike-falcon.yaml
# or drive it live with `glasssim live --scenario scenarios/falcon/pull-spike-falcon.yaml`.
# The session lasts 1 s and follows pull-spike.yaml's timeline by hand: it heats the top of the
# body in heat mode for 0.4 s, dips to the scripted grip point 1 mm inside the top, switches to
# pull, grips there and pulls up 8 mm in 0.6 s. A torch fixed on the bench (the heat pass below: a
# scenario's heat passes burn during replay and live) keeps the neck hot for the first 0.2 s of the
# pull, as the flame of pull-spike.yaml does; the neck then separates. Glass as it is
# (pull-spike.yaml, presets/glass.yaml); both flames burn at 2000 degC as pull-spike.yaml's.
base: pull-spike.yaml
name: pull-spike-falcon
description: "pull-spike driven by a Novint Falcon (recorded session or live device)"
falcon:
  scale: 0.25                  # scene metres per device metre: the 10 cm workspace spans 25 mm
  offset: [0, 0, 0.03]         # [m] device origin (libnifalcon's) 2.5 mm above the body's top
  rotation_deg: [90, 0, 0]     # device y (up) -> scene z, device z (toward the user) -> scene -y
  grip_button: 0               # button bit 0: hold to close the tweezers (pull mode)
  mode_button: 1               # button bit 1: each press toggles pull <-> heat
  tweezers_radius: 2.0e-3      # [m] as the scripted tweezers of pull-spike.yaml
  burner_radius: 5.0e-3        # [m]
  burner_temperature: 2000     # [degC] an oxygen-gas torch, as pull-spike.yaml's flame
  force_scale: 1.0             # [-] device newtons per scene newton (with --force-feedback)
  max_force: 4.0               # [N]
heat_passes:                   # the bench torch, on the spot from the grip until 0.6 s
  - {from: [0, 0, 0.0285], to: [0, 0, 0.0285], start: 0.4, duration: 0.2, radius: 5.0e-3,
     temperature: 2000}
solver:
  end_time: 1.0                # the session's end
  # Real time where the GPU can (docs/falcon.md): pull-spike's glass is 3e3-5e4 Pa s, whose
  # damping lifts the sound limit far above its 2.67e-4 s (docs/physics.md, "Stability limits"),
  # so dt auto steps at the body force limit itself (3.0e-3 s), 343 steps for the second; against
  # fixed steps of 1e-4 s the split (0.95-1 s) holds and the spike is 0.1 mm lower (2.39 mm).
  dt: auto
  dt_safety: 1
  dt_max: 3.0e-3
