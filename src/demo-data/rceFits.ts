// Numbers fitted by tools/demo/fitRce.ts to the RCE microfading series (g-patin/microfading, GPL-3.0),
// see SOURCE.md beside this file. Generated: edit the fit, not this file. Absorption shapes are
// Kubelka-Munk K/S excess over the paper support, normalised to 1 at the peak, on wavelengthsNm.

export const rceWavelengthsNm: readonly number[] = [400, 405, 410, 415, 420, 425, 430, 435, 440, 445, 450, 455, 460, 465, 470, 475, 480, 485, 490, 495, 500, 505, 510, 515, 520, 525, 530, 535, 540, 545, 550, 555, 560, 565, 570, 575, 580, 585, 590, 595, 600, 605, 610, 615, 620, 625, 630, 635, 640, 645, 650, 655, 660, 665, 670, 675, 680, 685, 690, 695, 700, 705, 710, 715, 720, 725, 730, 735, 740, 745, 750, 755, 760, 765, 770, 775, 780, 785, 790, 795, 800, 805, 810, 815, 820, 825, 830, 835, 840, 845, 850, 855, 860, 865, 870, 875, 880, 885, 890, 895, 900, 905, 910, 915, 920, 925, 930, 935, 940, 945, 950, 955, 960, 965, 970, 975, 980, 985, 990, 995, 1000];

/** Indigo print (MFT2, 380-780 nm measured; above 775 nm an exponential NIR tail, 20 nm e-fold);
    its wavelength-flat K/S floor (minimum over 420-520 nm) removed as non-selective darkening. */
export const indigoAbsorptionShape: readonly number[] = [0.38668, 0.2941, 0.19278, 0.1063, 0.05204, 0.0231, 0.01191, 0.00727, 0.00228, 0, 0.00415, 0.0118, 0.02066, 0.03225, 0.04834, 0.06584, 0.08256, 0.09803, 0.11291, 0.1288, 0.14769, 0.1691, 0.19358, 0.22122, 0.25211, 0.28536, 0.32058, 0.35618, 0.39048, 0.42089, 0.44658, 0.46884, 0.49129, 0.51666, 0.54726, 0.58232, 0.62035, 0.65854, 0.69356, 0.72485, 0.75227, 0.77721, 0.8027, 0.83054, 0.86198, 0.89549, 0.92908, 0.95835, 0.98035, 0.99432, 1, 0.99555, 0.9777, 0.94514, 0.8976, 0.83287, 0.74796, 0.64057, 0.51063, 0.36066, 0.19753, 0.03215, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];

/** Berberine print (MFT1, measured over the whole 400-1000 nm). */
export const berberineAbsorptionShape: readonly number[] = [1, 0.99302, 0.97779, 0.96319, 0.95056, 0.93746, 0.92415, 0.90271, 0.86658, 0.81821, 0.76365, 0.70174, 0.63291, 0.56044, 0.48869, 0.42161, 0.36235, 0.31215, 0.27037, 0.23592, 0.20788, 0.1852, 0.16676, 0.15143, 0.13851, 0.12735, 0.11756, 0.10894, 0.1013, 0.09401, 0.0868, 0.07996, 0.07373, 0.06809, 0.06295, 0.05829, 0.05401, 0.04999, 0.04615, 0.04252, 0.0393, 0.03668, 0.03457, 0.03257, 0.0304, 0.02811, 0.02583, 0.02368, 0.02178, 0.02021, 0.01896, 0.01785, 0.01669, 0.01548, 0.01435, 0.01335, 0.01243, 0.01157, 0.01076, 0.01, 0.00928, 0.00858, 0.00792, 0.00732, 0.00677, 0.00628, 0.00584, 0.00543, 0.00505, 0.00469, 0.00437, 0.0041, 0.00384, 0.00356, 0.00327, 0.00299, 0.00275, 0.00253, 0.00233, 0.00215, 0.00201, 0.00188, 0.00173, 0.00155, 0.0014, 0.00128, 0.00117, 0.00105, 0.00094, 0.00086, 0.00079, 0.00069, 0.00056, 0.00045, 0.00042, 0.00041, 0.00036, 0.00025, 0.00011, 0.00003, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];

/** Reflectance of the Japanese paper support, from the berberine print's NIR plateau (850-950 nm). */
export const rcePaperReflectance = 0.75917;

/** First-order loss rate of colourant per photometric dose (1/Mlx h), f = 1 - exp(-k Hv). */
export const rceFadingRates = {
  indigoOnPaper: { kPerMlxh: -0.003533, doses: 174, finalHvMlxh: 1.409, finalLostFraction: -0.00468 },
  berberineOnPaper: { kPerMlxh: 0.09694, doses: 18, finalHvMlxh: 0.18246, finalLostFraction: 0.0137 },
  bw1Wool: { kPerMlxh: 0.06876, doses: 175, finalHvMlxh: 1.417, finalLostFraction: 0.0979 },
  bw2Wool: { kPerMlxh: 0.01584, doses: 174, finalHvMlxh: 1.409, finalLostFraction: 0.0159 },
  bw3Wool: { kPerMlxh: 0.04630, doses: 174, finalHvMlxh: 1.409, finalLostFraction: 0.0514 },
} as const;
