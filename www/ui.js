// What the page's drawings share: the run colours (Okabe-Ito, safe for colour-blind viewers)
// with a dash pattern per run, and the projector scale that every text, line and the car
// drawing follow.
export const RUN_COLORS = ['#0072b2', '#d55e00', '#009e73', '#cc79a7', '#e69f00'];
export const RUN_DASHES = [[], [9, 4], [2, 3], [12, 3, 3, 3], [5, 2]];

export const UI = {
  /** text and line scale: 1, or more in projector mode */
  scale: 1,
  /** a darker grid and larger car in projector mode */
  projector: false,
};

/** A canvas font of `px` CSS pixels at the current scale. */
export function font(px, weight = '') {
  return `${weight ? weight + ' ' : ''}${Math.round(px * UI.scale)}px system-ui, sans-serif`;
}
