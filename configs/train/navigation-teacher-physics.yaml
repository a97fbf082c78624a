# issue #46: the teacher v3 (with memory) fine-tuned with the walker in the loop. SPEC §5 embeds the
# low-level student in the high level's transition dynamics; we train on the body tier for speed
# (SPEC Departures 2), so the fine-tune puts half of the robots on the physics tier: mujoco under the
# shipped low-level student (models/lowlevel/student.safetensors), batched over the robots
# (env.physics.controller_batch), the train randomisation preset with its pushes. there r7 and r8 are
# the real body's and joints' (docs/navigation-teacher.md). PGCL and the rewards are v3's.
# it resumes the shipped teacher's training state:
#   mkdir -p runs/highlevel-teacher-physics
#   cp models/highlevel/teacher-checkpoint.pt runs/highlevel-teacher-physics/checkpoint.pt
#   cp models/highlevel/teacher-metrics.csv runs/highlevel-teacher-physics/metrics.csv
#   hipan train --config configs/train/navigation-teacher-physics.yaml --out runs/highlevel-teacher-physics --resume
# issue #46 asks for it on the v8 low level: run it once v8 ships (until then the shipped one is v7).
base: navigation-teacher-v3-visits.yaml
max_wall_hours: 13.85    # the checkpoint's clock (9.85 h at iteration 6030) + issue #46's 4 h
ppo:
  resume_widening: []    # the checkpoint has the visits channel already
env:
  physics:
    share: 0.5           # issue #46: at least half of the robots in mujoco
    dr: train            # SPEC §6's train preset
    pushes: true         # and its pushes (every 10 s)
