# the navigation benchmark's start-goal tasks (SPEC §2; src/hipan/plan/task_sampler.h), read by
# hipan eval nav, hipan world tasks, hipan figure trajectories and hipan view
band_edges: [5.0, 10.0, 20.0, 30.0]  # m: the euclidean start-goal bands [5, 10], [10, 20], [20, 30] (SPEC §2)
per_band: 100                        # tasks per band (SPEC §2)
max_tries: 200000                    # draws per band before giving up (ours)
