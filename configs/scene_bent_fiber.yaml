# Two fibers given by their cap centres (nodes), both the same 60-degree arc of radius
# 20 mm in 4 elements: the first is stress-free in that shape (rest: as_given) and must
# stay bent; the second has a straight rest shape (rest: straight, the default) and
# straightens, its bending energy taken out by the global damping. They lie 10 mm apart
# in z, out of reach of each other (d = 2.4 mm).
experiment: scene
duration: 0.2                  # s
gravity: [0, 0, 0]
global_damping: 5.0            # 1/s

scene:
  fibers:
    - nodes: [[-0.010000, 0.002679, 0], [-0.005176, 0.000681, 0], [0, 0, 0],
              [0.005176, 0.000681, 0], [0.010000, 0.002679, 0]]
      diameter: 2.4e-3
      rest: as_given
    - nodes: [[-0.010000, 0.002679, 0.01], [-0.005176, 0.000681, 0.01], [0, 0, 0.01],
              [0.005176, 0.000681, 0.01], [0.010000, 0.002679, 0.01]]
      diameter: 2.4e-3
      rest: straight

output:
  directory: results
  sample_time: 0.005           # s
