import type { GuideText } from '../types.ts';

const t = String.raw;

/** Experiment 2: six-position calibration (English). */
export const CALIBRATION_EN: GuideText = {
  title: 'Experiment 2 · Six-position calibration',
  summary: 'Put each axis up and down and turn the phone through full circles to estimate the biases, scale factors and non-orthogonalities of its accelerometer and gyro.',
  screenHref: '#/calibrate',
  objectives: [
    'Understand the deterministic error model of an IMU: bias, scale factor and non-orthogonality.',
    'Carry out the six-position static test and the rotation test with a phone and a right-angle edge.',
    'Estimate the accelerometer parameters by least squares and the gyro parameters from static poses and 360° turns.',
    'Apply the compensation and judge what it improves and what it cannot.',
  ],
  arrangement: {
    duration: 'About 45 min: 15 min of measurements, the rest for processing and checks.',
    equipment: ['Your phone, out of its case if the case is not flat', 'A level table (check it with the leveling screen)', 'A box or thick book with a right-angle edge to press the phone against'],
    handIn: [
      'The calibration profile (JSON) of your phone.',
      'Tables of the biases, scale factors and non-orthogonalities with their 1σ and units.',
      'A check after compensation: the phone face up and face down, raw against calibrated.',
      'A short discussion of which terms matter for your phone.',
    ],
    before: 'Read the introduction guide; know the device frame by heart.',
  },
  theory: [
    {
      id: 'model',
      title: 'The error model (Niu et al. 2015, eq. 4–9)',
      blocks: [
        { kind: 'p', text: t`What the sensors output ($\hat{\ }$) is the true specific force $\mathbf{f}$ and angular rate $\boldsymbol{\omega}$ distorted by a matrix, shifted by a bias and corrupted by noise:` },
        { kind: 'p', text: t`$$\hat{\mathbf{f}} = (\mathbf{I} + \mathbf{S}_a + \mathbf{N}_a)\,\mathbf{f} + \mathbf{b}_a + \mathbf{w}_a$$` },
        { kind: 'p', text: t`$$\hat{\boldsymbol{\omega}} = (\mathbf{I} + \mathbf{S}_g + \mathbf{N}_g)\,\boldsymbol{\omega} + \mathbf{b}_g + \mathbf{w}_g$$` },
        { kind: 'p', text: t`$\mathbf{S}$ holds the scale-factor errors on its diagonal, $\mathbf{N}$ the non-orthogonalities (cross-coupling) off it:` },
        { kind: 'p', text: t`$$\mathbf{S} = \begin{bmatrix} s_x & 0 & 0 \\ 0 & s_y & 0 \\ 0 & 0 & s_z \end{bmatrix}, \qquad \mathbf{N} = \begin{bmatrix} 0 & n_{xy} & n_{xz} \\ n_{yx} & 0 & n_{yz} \\ n_{zx} & n_{zy} & 0 \end{bmatrix}$$` },
        { kind: 'p', text: t`Row = sensor output axis, column = true input axis: $n_{yx}$ is how much of a true $x$ input appears on the $y$ output. Knowing $\mathbf{M} = \mathbf{I} + \mathbf{S} + \mathbf{N}$ and $\mathbf{b}$, the compensation is` },
        { kind: 'p', text: t`$$\begin{gathered} \mathbf{f} = (\mathbf{I} + \mathbf{S}_a + \mathbf{N}_a)^{-1}\,(\hat{\mathbf{f}} - \mathbf{b}_a), \\ \boldsymbol{\omega} = (\mathbf{I} + \mathbf{S}_g + \mathbf{N}_g)^{-1}\,(\hat{\boldsymbol{\omega}} - \mathbf{b}_g) . \end{gathered}$$` },
        { kind: 'p', text: t`The noise $\mathbf{w}$ cannot be compensated; it is what the Allan experiment measures.` },
      ],
    },
    {
      id: 'six-position',
      title: 'Six positions and least squares',
      blocks: [
        { kind: 'figure', figure: 'six-poses', caption: t`The six poses: $+x$, $-x$, $+y$, $-y$, $+z$, $-z$ pointing up. In each the true specific force is $\pm g$ on one axis and zero on the others.` },
        { kind: 'p', text: t`Simple sums already give most of it. With axis $x$ up and down, $\hat f_x^{\uparrow} = (1+s_x)\,g + b_x$ and $\hat f_x^{\downarrow} = -(1+s_x)\,g + b_x$, so` },
        { kind: 'p', text: t`$$\begin{gathered} b_x = \frac{\hat f_x^{\uparrow} + \hat f_x^{\downarrow}}{2}, \\ s_x = \frac{\hat f_x^{\uparrow} - \hat f_x^{\downarrow}}{2g} - 1, \\ n_{yx} = \frac{\hat f_y^{\uparrow} - \hat f_y^{\downarrow}}{2g} . \end{gathered}$$` },
        { kind: 'p', text: t`All twelve parameters at once: stack the six averaged outputs as the columns of $\mathbf{U}$ ($3\times 6$) and the true inputs, extended by a row of ones, as the columns of $\mathbf{A}$ ($4\times 6$):` },
        { kind: 'p', text: t`$$\begin{gathered} \mathbf{U} = [\,\mathbf{M}\ \ \mathbf{b}\,]\,\mathbf{A}, \\ \mathbf{A} = \begin{bmatrix} g & -g & 0 & 0 & 0 & 0 \\ 0 & 0 & g & -g & 0 & 0 \\ 0 & 0 & 0 & 0 & g & -g \\ 1 & 1 & 1 & 1 & 1 & 1 \end{bmatrix} \end{gathered}$$` },
        { kind: 'p', text: t`and the least-squares solution (Niu et al. 2015, Appendix A) is` },
        { kind: 'p', text: t`$$[\,\mathbf{M}\ \ \mathbf{b}\,] = \mathbf{U}\,\mathbf{A}^{\mathsf{T}}\left(\mathbf{A}\mathbf{A}^{\mathsf{T}}\right)^{-1} .$$` },
        { kind: 'p', text: t`Eighteen measured numbers determine twelve unknowns; the residuals show how well the model and your poses fit.` },
      ],
    },
    {
      id: 'gyro',
      title: 'The gyros: static poses and 360° turns',
      blocks: [
        { kind: 'p', text: t`At rest the gyro senses the Earth rate; its vertical part $\omega_U = \omega_{ie}\sin L$ enters axis $i$ with opposite signs when the axis points up and down, so the up/down pair cancels it: $b_i = (\bar\omega_i^{\uparrow} + \bar\omega_i^{\downarrow})/2$.` },
        { kind: 'p', text: t`The Earth rate ($15\ ^\circ/\mathrm{h}$) is far too small to reveal a scale factor: a 1 % error would change it by $0.15\ ^\circ/\mathrm{h}$, deep in the noise. Instead the phone is turned through exactly one full circle about the up axis $j$, counter-clockwise and then clockwise. Integrating the bias-corrected output over each turn,` },
        { kind: 'p', text: t`$$\begin{gathered} \int (\hat{\boldsymbol{\omega}} - \mathbf{b}_g)\,\mathrm{d}t = \mathbf{M}_g\,(\pm 2\pi\,\mathbf{e}_j), \\ \mathbf{M}_g[:, j] = \frac{\int_{\circlearrowleft} - \int_{\circlearrowright}}{4\pi}  \end{gathered}$$` },
        { kind: 'p', text: t`($\circlearrowleft$ counter-clockwise, $\circlearrowright$ clockwise; $\mathbf{e}_j$ the unit vector of axis $j$), which gives the scale factor $s_j = M_{jj} - 1$ and the column of non-orthogonalities $n_{ij}$. A 1 % scale error makes a 360° turn read 363.6°.` },
      ],
    },
    {
      id: 'edge',
      title: 'Why the right-angle edge matters',
      blocks: [
        { kind: 'p', text: t`If a pose is off by a small angle $\delta$, the up axis loses only $g(1-\cos\delta) \approx g\delta^2/2$ (150 ppm for $1^\circ$), but an axis that should read zero gets $g\sin\delta \approx g\delta$ — for $1^\circ$ that is $0.17\ \mathrm{m/s^2}$, and unless it cancels between up and down it is taken for a non-orthogonality of 17 500 ppm. A level table and a true right angle matter more than long averaging.` },
      ],
    },
  ],
  procedure: [
    { text: 'Check the table with the leveling screen (roll and pitch within a few tenths of a degree). Put the box against which you will press the phone on the table.' },
    { text: 'Open Calibration. Choose the sensors (or the virtual phone to practise) and the static time per pose (20 s is a good start).' },
    { text: t`Static poses: put each axis up and then down, pressing the phone against the edge — right edge up ($+x$), left edge up ($-x$), top up ($+y$), bottom up ($-y$), face up ($+z$), face down ($-z$). Let go and keep still; the app starts when the phone is still and moves on by itself.`, figure: { figure: 'six-poses', caption: 'Stand the phone on an edge against the box for ±x and ±y; lay it flat for ±z. Hands off while it records.' } },
    { text: 'Turns: with each axis up, slide the phone once around, 360° counter-clockwise seen from above, back against the edge at the start mark; then the same clockwise.', figure: { figure: 'edge-turn', caption: 'Start and end each turn pressed against the same edge at the same mark, so that the turn is exactly 360°.' } },
    { text: 'Before the results appear, predict the sign and size of the z-accelerometer bias.' },
    { text: 'Read the tables: the parameters, their 1σ and the residuals; the app flags values outside typical ranges. Save the profile.' },
    { text: 'Check it: lay the phone face up and face down and compare raw with calibrated specific force; both should give g with the calibration.' },
  ],
  pitfalls: [
    { title: 'Holding the phone by hand.', text: 'A hand never holds still: the mean moves and the noise grows, and the wizard rejects the pose. Press it against the edge, let go, then wait.' },
    { title: 'A wobbling or tilted table.', text: 'A tilt appears as a non-orthogonality (see the theory); a wobble as noise. A heavy table, checked with the leveling screen, is worth the effort.' },
    { title: 'The case and the camera bump.', text: 'A phone lying on its camera bump is tilted by a degree or so. Take it out of the case, or put it on a flat book so it rests evenly.' },
    { title: 'Chrome\'s rounding.', text: t`With $0.1\ \mathrm{m/s^2}$ steps and a very quiet sensor, the average of rounded samples can be off by up to half a step, $0.05\ \mathrm{m/s^2}$: that is the bias resolution in Chrome.` },
    { title: 'Turns that are not 360°.', text: 'Stopping a few degrees short shows up directly as a scale-factor error. Use the start mark; turn smoothly, in a few seconds, without lifting the phone.' },
    { title: 'The screen locks or the page closes.', text: 'The browser delivers no samples then. The app keeps the screen on while the wizard runs; if the page was closed anyway, open the calibration screen again and continue: the steps already accepted are kept, the gap is marked, and the step in progress starts again.' },
    { title: 'Temperature.', text: 'Biases change with temperature. Calibrate at the temperature you will use the phone at, not right after charging or in the sun.' },
    { title: 'iOS gyro bias correction.', text: 'Core Motion may already remove the gyro bias, so iPhones can show a gyro bias near zero that changes during the session. Report it as such.' },
  ],
  questions: [
    { paper: true, q: 'How do the deterministic errors (biases, scale factors, non-orthogonalities) affect the navigation solution? Take Table 4’s accelerometer bias b_z = 8066 mGal: how far does it alone carry the position in 60 s?', hint: t`An uncompensated accelerometer bias is integrated twice: $\tfrac12 b t^2 = \tfrac12 \cdot 0.0807\,\mathrm{m/s^2} \cdot (60\,\mathrm s)^2 \approx 145$ m, the paper's "about 150 m". Scale-factor and non-orthogonality errors act like a bias that depends on the attitude and the rotation (a 17 000 ppm $m_{xz}$ turns 1 g on z into 0.17 m/s² on x).` },
    { paper: true, q: 'Why are "two positions" used for each axis, up and down?', hint: t`In the up pose the axis reads $b + (1+s)g$, in the down pose $b - (1+s)g$: half the sum is the bias, half the difference over $g$ is $1+s$. One position cannot separate the bias from the scale factor; the pair cancels the one in the other, and the errors of gravity's value and of the other axes cancel to first order.` },
    { q: 'How many parameters does the accelerometer model have, and how many numbers do the six poses give? What do the residuals tell you?', hint: 'Twelve unknowns (3 biases, 3 scale factors, 6 non-orthogonalities) against 18 measurements; large residuals mean a pose was not what the model assumed.' },
    { q: t`Why does a $1^\circ$ error of the edge mainly change the non-orthogonalities and hardly the scale factors?`, hint: t`First order ($g\sin\delta$) on the other axes, second order ($g(1-\cos\delta)$) on the up axis.` },
    { q: 'Why can the Earth rate not be used to calibrate a phone gyro\'s scale factor, while a 360° turn by hand against an edge can?' },
    { q: 'Did your prediction of the z-accelerometer bias come true? What sign and size did you expect and why?' },
    { q: 'Repeat the calibration tomorrow. Are the biases the same? Compare the difference with the bias instability from the Allan experiment.', hint: 'Turn-on to turn-on repeatability and temperature dependence are not in the Allan plot, which sees one run only.' },
    { q: t`$\mathbf{N}$ has six independent terms. What does its symmetric part describe, and what the antisymmetric part?`, hint: 'The symmetric part is true non-orthogonality of the sensor axes; the antisymmetric part is a small rotation of the whole sensor triad against the phone\'s case.' },
    { q: 'After compensation, what is left that limits the accuracy?' },
  ],
};
