# A few handovers on the paper's three objects: see docs/scenarios.md for the fields.
seed: 11
trials:
  - name: cube, push then pull back
    object: {shape: cube, mass: 0.06}
    perturbations:
      - {kind: pull, direction: front, magnitude: 2.0, onset: 0.8, duration: 1.4, rise: 0.4}
      - {kind: pull, direction: back, magnitude: 3.0, onset: 3.0, duration: 2.0, rise: 0.7}
  - name: cylinder, bump and twist, never released
    object: {shape: cylinder, mass: 0.05}
    perturbations:
      - {kind: impulse, direction: up, magnitude: 8.0, onset: 0.8, duration: 0.02, rise: 0.0}
      - {kind: torque, axis: yaw, magnitude: 0.03, onset: 2.0, duration: 1.2, rise: 0.3}
      - {kind: hold, magnitude: 0.3, onset: 3.5, duration: 2.0, rise: 0.3, tremor: 0.05}
  - name: octagonal prism, slanted pull back
    object: {shape: octagonal_prism, mass: 0.05}
    perturbations:
      - {kind: pull, direction: back, magnitude: 2.5, onset: 1.0, duration: 2.0, rise: 0.6, off_axis_deg: 15, tremor: 0.05}
  - name: cube, the thumb's BioTAC freezes during a pull back, held
    object: {shape: cube, mass: 0.06}
    perturbations:
      - {kind: pull, direction: back, magnitude: 3.0, onset: 1.0, duration: 2.0, rise: 0.7}
    faults:
      - {kind: frozen, finger: TH, onset: 1.1, duration: 1.5}
