# One DEM step per 1e-3 s coupling step with stiff contacts: far above the stability limit. The
# DEM must refuse rather than explode.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-3}
solid:
  executable: dem
  particles:
    - {id: 1, position: [0.0, 0.0], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1.0e5, restitution: 0.5}
coupling: {subcycles: 1}
output: {progress: off}
