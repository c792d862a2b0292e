# The materials library, shared by the plugins (impact, coating, dem) and by the workflows'
# particles: and materials: sections (docs/writing-workflows.md). SI or values with units
# (as in a workflow: `3.3 GPa`, `35.9 mJ/m^2`). Each material has exactly the fields
#   density, youngs_modulus, poisson_ratio, yield_stress, surface_energy_dispersive,
#   surface_energy_polar, hamaker
# plus `doc` and `sources` (field -> where the value comes from). "Thesis" is B. Chaudhuri,
# Simulation and modeling of magnetically-assisted impaction coating (MAIC) process for dry
# particle coating, PhD thesis, NJIT, 2000; "ERRATA" is the project's check of it
# (docs/errata.md). "yield_stress" is the uniaxial yield stress Y (docs/errata.md I42). A workflow picks a material by key (`guest: alumina`), with overrides
# (`guest: {like: alumina, poisson_ratio: 0.22}`), or defines one inline with every field; its
# `materials` parameter may name another file in this format.

pmma:
  doc: >
    PMMA (polymethyl methacrylate), the host of the thesis (Table 3.1). Table 3.1 also gives a
    Knoop hardness of 21 (no unit; not used). The Table 3.1 values are questionable as material
    data (docs/errata.md I27: real PMMA has nu 0.35-0.40 and a yield stress of 70-100 MPa) but are the
    thesis's inputs, kept so that its numbers can be reproduced.
  density: 1190 kg/m^3
  youngs_modulus: 3300 MPa
  poisson_ratio: 0.5
  yield_stress: 15 MPa
  surface_energy_dispersive: 35.9 mJ/m^2
  surface_energy_polar: 4.3 mJ/m^2
  hamaker: 8.442e-20 J
  sources:
    density: thesis Table 3.1
    youngs_modulus: thesis Table 3.1
    poisson_ratio: thesis Table 3.1 (docs/errata.md I27 - real PMMA 0.35-0.40)
    yield_stress: >-
      thesis Table 3.1 gives 5-15 MPa; the thesis uses 15 MPa in chapter 3 (sec. 3.2), taken here
    surface_energy_dispersive: thesis Table 3.1
    surface_energy_polar: thesis Table 3.1
    hamaker: >-
      thesis sec. 4.4.1, A = 2.1e-21 J x 40.2 (the total surface energy in mJ/m^2); docs/errata.md I33 -
      from the dispersive part alone (35.9 mJ/m^2) it would be 7.539e-20 J

alumina:
  doc: >
    Alumina (Al2O3), the guest of the thesis (Table 3.1). Table 3.1 also gives a Knoop hardness
    of 2100 (no unit; not used). docs/errata.md I27: alumina is brittle; its "yield stress" of 70 MPa is
    the thesis's input, not a physical yield stress (its compressive strength is several GPa).
  density: 3970 kg/m^3
  youngs_modulus: 345 GPa
  poisson_ratio: 0.26
  yield_stress: 70 MPa
  surface_energy_dispersive: 100 mJ/m^2
  surface_energy_polar: 540 mJ/m^2
  hamaker: 14e-20 J
  sources:
    density: thesis Table 3.1
    youngs_modulus: thesis Table 3.1
    poisson_ratio: thesis Table 3.1
    yield_stress: thesis Table 3.1 (docs/errata.md I27)
    surface_energy_dispersive: thesis Table 3.1
    surface_energy_polar: thesis Table 3.1
    hamaker: thesis sec. 4.4.1 (a literature value there)

argon:
  doc: >
    Solid argon, the material of the thesis's molecular dynamics particles (sec. 2.2), with
    the thesis's Lennard-Jones argon (epsilon 1.725e-21 J, sigma 3.44e-10 m, m 6.624e-26 kg).
    The density is computed, not quoted; the yield stress is an assumption (see sources).
  density: 1749.3 kg/m^3
  youngs_modulus: 2.58 GPa
  poisson_ratio: 0.347
  yield_stress: 1 MPa
  surface_energy_dispersive: 0.043 J/m^2
  surface_energy_polar: 0 J/m^2
  hamaker: 9.03e-20 J
  sources:
    density: >-
      computed - m rho*/sigma^3 with the thesis's LJ argon m = 6.624e-26 kg, sigma = 3.44e-10 m
      (sec. 2.2, Table 2.2; docs/errata.md I4 - Table 2.1's 3.44e-11 is a typo) and the reduced density
      1.075 of the FCC crystal with a 2.5 sigma cutoff: 6.624e-26 x 1.075 / (3.44e-10)^3 =
      1749.3 kg/m^3
    youngs_modulus: thesis sec. 2.2 (2.58e9 Pa)
    poisson_ratio: thesis sec. 2.2
    yield_stress: >-
      ASSUMED, not from the thesis (which gives none) and not from a checked source - an
      order-of-magnitude placeholder for a soft rare-gas solid; psi scales as y^(5/2), so set it
      explicitly (yield_stress parameter or an override) for any argon result that depends on it
    surface_energy_dispersive: >-
      thesis sec. 2.2, gamma = 43 erg/cm^2 = 0.043 J/m^2, taken as dispersive (argon is non-polar)
    surface_energy_polar: argon is non-polar (0; the thesis gives only one surface energy)
    hamaker: thesis sec. 2.2, A = 2.1e-21 J x 43 = 9.03e-20 J (ERRATA §5)

magnet:
  doc: >
    The magnetic particles of the thesis's MAIC simulations (sec. 4.3-4.4; 2.36 mm particles of
    density 4.7 g/cm^3, e.g. "100 magnets correspond to 3.2 g"). Only the density is from the
    thesis; it gives no elastic or surface data, so every other value is ASSUMED for a sintered
    hard ferrite (not from the thesis, not from a checked source).
  density: 4.7 g/cm^3
  youngs_modulus: 150 GPa
  poisson_ratio: 0.28
  yield_stress: 700 MPa
  surface_energy_dispersive: 100 mJ/m^2
  surface_energy_polar: 0 J/m^2
  hamaker: 2.05e-19 J
  sources:
    density: thesis sec. 4.3 ("magnets have a density of 4.7 g/cc")
    youngs_modulus: ASSUMED, not from the thesis - typical order for a sintered hard ferrite
    poisson_ratio: ASSUMED, not from the thesis - typical order for a sintered hard ferrite
    yield_stress: >-
      ASSUMED, not from the thesis - a brittle ceramic has no yield stress; a compressive-strength
      order of magnitude, so that the plastic theories can run
    surface_energy_dispersive: ASSUMED, not from the thesis - an oxide-like value (alumina's Table 3.1 value)
    surface_energy_polar: ASSUMED, not from the thesis (0)
    hamaker: >-
      ASSUMED, not from the thesis - 24 pi D0^2 gamma_d with Israelachvili's D0 = 0.165 nm and the
      assumed gamma_d = 100 mJ/m^2 (engine hamaker_from_surface_energy)
