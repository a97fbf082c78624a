# the teacher v3 with memory (issue #44 §5, a declared departure: SPEC Departures): v3's recipe, the
# observation widened by a visits channel beside M_2.5D (the state count as the robot saw it this
# episode, 1 - 1/sqrt(1 + visits) per 0.5 m cell at M_2.5D's 31 x 21 cells; sense/visit_counts.h),
# read by M_2.5D's convolution as its second input channel. the paper's teacher has none: issue #44
# asks for memory when the high-detour SR stays under 85 % at half the budget, measured against the
# memoryless run at equal samples. it resumes v3's checkpoint (copy it into the run folder, then
# --resume): every weight carries over, the channel's inputs start at zero weight (ppo.resume_widening),
# so it starts as v3 acts; its optimiser starts afresh
base: navigation-teacher-v3.yaml
env:
  visit_channel: true
ppo:
  unnormalized_slices: [map3d, map25d, visits25d]   # the channel is in [0, 1], as the maps
  resume_widening: [visits25d]
  network:
    spatial:
      slices: [map3d, map25d, visits25d]
