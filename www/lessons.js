// Guided exercises built on the presets (docs/teaching.md has the long form). Each step's
// "Set this up" loads a preset, sets keys, picks the plots and the view, and runs; "What you
// should see" is what the run shows (tests/e2e/lessons.test.mjs checks each claim against the
// run's numbers).
export const LESSONS = [
  {
    id: 'understeer',
    title: '1. Understeer, oversteer and the characteristic speed',
    readMore: 'Thesis ch. 4.2 (the HANDSIM default car, Fig 4.7).',
    steps: [
      {
        text: 'Run the HANDSIM default car at 2° constant steer.',
        setup: { preset: 'handsim-default-constant-steer', plots: ['yaw_rate_degps', 'lat_acc_mps2', 'sideslip_deg', 'steer_deg'] },
        see: 'The summary says "understeer" (the rear axle is stiffer than the front, taking the CG position into account) and gives the characteristic speed: the speed at which this car turns most for a given steer.',
      },
      {
        text: 'Sweep the speed from 10 km/h to 1.5 times the characteristic speed.',
        setup: { preset: 'handsim-default-constant-steer', view: 'sweep', sweep: { key: 'speed_kmh', from: 10, to: 'characteristic', step: 10 } },
        see: 'The steady yaw gain r/δ (top plot) rises with speed, peaks at the characteristic speed and falls beyond it.',
      },
      {
        text: 'Swap the cornering stiffnesses: the front axle stiffer than the rear.',
        setup: {
          preset: 'handsim-default-constant-steer',
          set: { 'vehicle.tyre.cornering_stiffness_front_n_per_rad': 45000, 'vehicle.tyre.cornering_stiffness_rear_n_per_rad': 35000 },
        },
        see: 'The summary now says "oversteer" and gives a critical speed instead: above it the car is unstable and a run loses control.',
      },
    ],
  },
  {
    id: 'speed',
    title: '2. How speed breaks path following',
    readMore: 'Thesis ch. 5.4, Tables 5.1 and 5.2.',
    steps: [
      {
        text: 'Run the Formula Student path at 30 km/h.',
        setup: { preset: 'fs-table-5-1-30kmh-2dof' },
        see: 'Every target is hit: the car passes within 1 m of each (the summary\'s misses), and the targets are drawn as filled circles.',
      },
      {
        text: 'Drive the same path at 55 km/h. (Or slide the Speed slider beside the field from 30 to 55 km/h: the car re-drives as you slide.)',
        setup: { preset: 'fs-table-5-1-30kmh-2dof', set: { speed_kmh: 55, duration_s: 40 } },
        see: 'A target is missed by more than 1 m and the path driven is longer than at 30 km/h: the pilot turns late and runs wide.',
      },
      {
        text: 'Switch to the 4DOF model (with roll and load transfer) at 45 km/h.',
        setup: { preset: 'fs-table-5-1-30kmh-2dof', set: { model: '4dof', speed_kmh: 45, duration_s: 40 } },
        see: 'The 4DOF car misses a target at 45 km/h, where the 2DOF car hits all seven: load transfer costs cornering grip, so the 4DOF car misses first.',
      },
      {
        text: 'Move target 3 to (96, 26): a much sharper corner.',
        setup: { preset: 'fs-table-5-1-40kmh-2dof', set: { 'manoeuvre.points_m.3': [96, 26] } },
        see: 'The car cannot make the sharper corner: it misses target 4 by about 6 m and target 5 by about 2 m, then recovers and hits the last two. The default target-advance rule ("crossing") sends it after one target at a time, so none is skipped.',
      },
      {
        text: 'Keep the sharp corner and set Target advance (in the Driver group) to "behind", the rule as the thesis prints it (5.3.1).',
        setup: { preset: 'fs-table-5-1-40kmh-2dof', set: { 'manoeuvre.points_m.3': [96, 26], 'driver.target_advance': 'behind' } },
        see: 'Once the car has passed target 4, the targets after it already lie behind the car, and this rule passes them all at once: the summary counts them as skipped, not hit, and the run ends within seconds with most of the path undriven.',
      },
    ],
  },
  {
    id: 'yaw',
    title: '3. What the yaw-rate controller does in the slalom',
    readMore: 'Thesis ch. 7.3 (the fuzzy yaw-rate controller, Figs 7.7-7.9).',
    steps: [
      {
        text: 'Run the slalom at 40 km/h without yaw control.',
        setup: { preset: 'yaw-slalom-40kmh-without-yaw-control', plots: ['yaw_rate_degps', 'brake_fl_mpa', 'brake_fr_mpa', 'speed_kmh'] },
        see: 'All targets are hit, and the brakes are almost unused: only the speed controller touches them (the summary\'s Max brake pressure is a few hundredths of an MPa).',
      },
      {
        text: 'Turn on yaw-rate control by braking.',
        setup: {
          preset: 'yaw-slalom-40kmh-without-yaw-control',
          set: { 'driver.yaw_control': true },
          plots: ['yaw_rate_degps', 'brake_fl_mpa', 'brake_fr_mpa', 'yaw_rate_ref_degps'],
          means: ['brake_fl_mpa', 'brake_fr_mpa'],
        },
        see: 'The controller brakes single front wheels toward the reference yaw rate (the grey dashed line on the yaw-rate plot) with up to about 2 MPa, a sixth of the 13 MPa maximum (the red line on the brake plots, which draw the pressure averaged over 0.1 s: the controller switches it at every sample). The path hardly changes: the distance driven differs by under 1 %. In our runs this controller does not visibly improve this slalom.',
      },
    ],
  },
  {
    id: 'drivers',
    title: '4. Why a fuzzy driver?',
    readMore: 'Thesis ch. 5 and 9; docs/drivers.md (the laws, their sources and defaults) and docs/driver-comparison.md.',
    steps: [
      {
        text: 'Run the Fuzzy Pilot on the Formula Student path at 45 km/h.',
        setup: { preset: 'fs-table-5-1-45kmh-2dof', plots: ['swa_deg', 'yaw_rate_degps', 'lat_acc_mps2', 'speed_kmh'] },
        see: 'Every target is hit, but the steering wheel jumps by tens of degrees from one sample to the next (the steering-wheel plot): the summary\'s Steering rate is several hundred deg/s RMS. The pilot knows no path between the targets, only the angles and the distance to the next two.',
      },
      {
        text: 'Compare the drivers on the same car, targets and speed (Drivers tab).',
        setup: { preset: 'fs-table-5-1-45kmh-2dof', view: 'drivers', compare: true },
        see: 'Pure pursuit, Stanley and the preview driver, which follow a smooth curve through the targets, also hit all seven, drive a shorter path in less time and steer with about a tenth of the Fuzzy Pilot\'s steering rate. What they need and the pilot does not: a path between the targets and (the preview driver) a model of the car.',
      },
      {
        text: 'Compare them again at 55 km/h.',
        setup: { preset: 'fs-table-5-1-45kmh-2dof', set: { speed_kmh: 55 }, view: 'drivers', compare: true },
        see: 'Now every driver misses at least one target by more than 1 m: at a constant speed the corners are too sharp for this car whoever steers. No law rescues a speed the tyres cannot carry.',
      },
      {
        text: 'Let Stanley plan its speed: slow for the corners, up to 60 km/h between them.',
        setup: { preset: 'fs-table-5-1-45kmh-2dof', set: { 'driver.kind': 'stanley', 'driver.speed_plan': { max_kmh: 60 } }, plots: ['speed_kmh', 'lat_acc_mps2', 'swa_deg', 'yaw_rate_degps'] },
        see: 'All seven targets are hit and the path takes less time than at a constant 45 km/h (the thesis\'s Fuzzy Pilot: 22.66 s): the speed plot shows the planned speed (grey) falling before each corner. The thesis\'s future work asked for exactly this: a driver that also uses the brakes and the throttle.',
      },
    ],
  },
  {
    id: 'tests',
    title: '5. Understeer gradient and transient response',
    readMore: 'ISO 4138, ISO 7401; docs/tests.md (the definitions as this page runs them).',
    steps: [
      {
        text: 'Run the steady-state circle test (ISO 4138) on the CarSimEd car: the speed rises run by run on a 40 m circle.',
        setup: { preset: 'carsimed-constant-steer-40kmh', view: 'tests', test: 'iso4138-constant-radius' },
        see: 'The understeer gradient is about 1 deg/g: the car needs more steer the harder it corners (understeer), and its characteristic speed is about 140 km/h. It holds the circle up to about 6.7 m/s², where the steer in the handling diagram bends upward.',
      },
      {
        text: 'Step the steering at 80 km/h (ISO 7401), sized for 4 m/s².',
        setup: { preset: 'carsimed-constant-steer-40kmh', set: { speed_kmh: 80 }, view: 'tests', test: 'iso7401-step' },
        see: 'The yaw rate reaches 90 % of its steady value about a quarter of a second after the steer\'s midpoint and overshoots by about 10 %; the lateral acceleration takes about twice as long.',
      },
      {
        text: 'Measure the frequency response at 80 km/h: one sine steer per frequency from 0.1 to 2 Hz.',
        setup: { preset: 'carsimed-constant-steer-40kmh', set: { speed_kmh: 80 }, view: 'tests', test: 'iso7401-frequency' },
        see: 'The yaw-rate gain is nearly flat up to 0.3 Hz and falls to about three quarters of it at 1 Hz, where the yaw rate lags the steer by about 50°.',
      },
      {
        text: 'Make the rear tyres 15 % weaker (Tyre → Rear tyre scale 0.85) and step the steering again.',
        setup: { preset: 'carsimed-constant-steer-40kmh', set: { speed_kmh: 80, 'vehicle.tyre.scale_rear': 0.85 }, view: 'tests', test: 'iso7401-step' },
        see: 'With less grip at the rear the car no longer understeers: the steady yaw-rate gain rises by about 40 %, the same steer turns it much more, and the yaw rate takes about twice as long to settle.',
      },
    ],
  },
  {
    id: 'tune',
    title: '6. Tune the pilot',
    readMore: 'Thesis ch. 9 (learning the membership functions); docs/tuning.md (the search, the cost and the committed tuned system).',
    steps: [
      {
        text: 'Drive the Formula Student path at 55 km/h with the thesis\'s pilot D1, and open the Fuzzy tab.',
        setup: { preset: 'fs-table-5-1-55kmh-2dof', view: 'fuzzy' },
        see: 'D1 misses target 3 by about 2.7 m (a red diamond on the track). The Fuzzy tab shows D1: its membership functions, 105 rules and the control surface.',
      },
      {
        text: 'Open "Tune this system", set the speed to 55 km/h, the budget to 200 and the seed to 1, and press Tune.',
        setup: { preset: 'fs-table-5-1-55kmh-2dof', view: 'fuzzy', tune: { speeds: '55', budget: 200, seed: 1 } },
        see: 'The best cost falls from about 187 s (19.7 s of driving plus 100 s for each metre that target 3 was missed beyond 1 m) to about 19.4 s, and the best run so far is drawn on the track as it improves.',
      },
      {
        text: 'Open the result in the editor and press Drive with this system.',
        setup: { preset: 'fs-table-5-1-55kmh-2dof', view: 'fuzzy', tune: { speeds: '55', budget: 200, seed: 1 }, openTuned: true, drive: true },
        see: 'Every target is now hit within 1 m, and the path takes about 19.4 s against D1\'s 19.7 s; both runs are overlaid. The membership functions moved by a few degrees: D1\'s are drawn dashed beneath the tuned ones.',
      },
      {
        text: 'Drive at 60 km/h with the committed tuned system (Fuzzy system: path-2dof-tuned, tuned on 45, 55 and 60 km/h), D1 beside it.',
        setup: { preset: 'fs-table-5-1-60kmh-2dof', set: { 'driver.fis': 'path-2dof-tuned' }, compareWith: { 'driver.fis': 'path-2dof' } },
        see: 'D1 runs wide at target 3 and loses control after 9 s; the tuned system hits all seven targets within 1 m in about 17.1 s. At 45 km/h it is about 5 % faster than D1 (22.1 against 23.3 s).',
      },
    ],
  },
];
