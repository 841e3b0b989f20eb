//! Default thrust-coefficient curve of the NREL 5 MW reference turbine.
//!
//! Source: the steady-state operating points of Jonkman et al. (2009), NREL/TP-500-38060, from
//! FAST runs (NREL/turbine-models, `Offshore/NREL_5MW_126_RWT.csv`, and
//! NREL/wind-hybrid-open-controller, `examples/NREL5MW_WindSpeedRelationships.txt`). The
//! RotThrust of those runs includes the rotor weight along the 5 deg tilted shaft (about 94 kN),
//! so this table is the aerodynamic C_T that NREL FLORIS ships (`turbine_library/nrel_5MW.yaml`,
//! `thrust_coefficient`, "based on" the corrected turbine-models curve): C_T = (RotThrust - 94 kN)
//! / (1/2 rho A U^2). Rated wind 11.4 m/s; at 8 m/s C_T = 0.787 and the rotor turns at 9.156 rpm.

/// (wind speed [m/s], C_T).
pub const CT_TABLE: [(f64, f64); 23] = [
    (3.0, 1.132034888),
    (4.0, 0.999470963),
    (5.0, 0.917697381),
    (6.0, 0.860849503),
    (7.0, 0.815371198),
    (8.0, 0.787127977),
    (9.0, 0.785839257),
    (10.0, 0.783812219),
    (11.0, 0.755242872),
    (12.0, 0.542912273),
    (13.0, 0.399312061),
    (14.0, 0.310517829),
    (15.0, 0.248633226),
    (16.0, 0.203543725),
    (17.0, 0.169616419),
    (18.0, 0.143478955),
    (19.0, 0.122938861),
    (20.0, 0.106515296),
    (21.0, 0.093026095),
    (22.0, 0.081648606),
    (23.0, 0.072197368),
    (24.0, 0.064388275),
    (25.0, 0.057782745),
];
