// Guided exercises built on the presets (docs/teaching.md has the long form).
export const LESSONS = [
  {
    id: 'understeer',
    title: '1. Understeer, oversteer and the characteristic speed',
    preset: 'handsim-default-constant-steer',
    steps: [
      'Run the HANDSIM default car at 2° constant steer. The summary shows the steer characteristic (understeer: b·Cr > a·Cf) and the characteristic speed.',
      'Open the Sweep view and sweep the speed: the yaw gain r/δ rises, peaks at the characteristic speed and falls (Fig 4.7 of the thesis).',
      'Swap the cornering stiffnesses (front 45000, rear 35000 N/rad): the car oversteers, the summary gives a critical speed instead, and above it the run loses control.',
    ],
  },
  {
    id: 'speed',
    title: '2. How speed breaks path following',
    preset: 'fs-table-5-1-30kmh-2dof',
    steps: [
      'Run the Formula Student path at 30 km/h: every target is green (hit within 1 m).',
      'Raise the speed to 45, 50, 55 km/h (each run is drawn over the last): misses grow and the path gets longer — Table 5.2 of the thesis.',
      'Switch the model to 4DOF: load transfer costs cornering power and the 4DOF car misses first.',
      'Drag a target to make a corner sharper and watch where the pilot gives up.',
    ],
  },
  {
    id: 'yaw',
    title: '3. What yaw control does in the slalom',
    preset: 'yaw-slalom-40kmh-without-yaw-control',
    steps: [
      'Run the slalom at 40 km/h without yaw control and look at the yaw rate plot.',
      'Tick "Yaw-rate control by braking" in the Driver group: the controller brakes single wheels to follow the neutral-steer reference yaw rate (add the channel "Reference yaw rate" to a plot).',
      'Plot the brake pressures: the thesis reports brake forces of 1/40 to 1/10 of the maximum.',
    ],
  },
];
