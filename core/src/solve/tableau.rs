//! The coefficients of the integrators, as data: a method's file reads its stages from here, so
//! that a tableau is checked against its source in one place and a new method of the same family
//! is a new table, not new code.

/// An explicit embedded Runge-Kutta pair with a continuous extension, in Hairer's DOPRI5 form:
/// stage `i` is `f(t + c[i] h, y + h sum_j a[i][j] k_j)`, the solution the last stage's point
/// (first same as last), the error estimate `h sum_j e[j] k_j` (with `k_7 = f(y1)`), and the
/// dense output's fifth coefficient `h sum_j d[j] k_j`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExplicitTableau<const S: usize> {
    /// The nodes `c_i`.
    pub c: [f64; S],
    /// The stage weights `a_ij` (row `i` of stage `i`, below the diagonal).
    pub a: [[f64; S]; S],
    /// The weights of the error estimate, `b_i - b*_i`.
    pub e: [f64; S],
    /// The weights of the dense output's last coefficient.
    pub d: [f64; S],
}

/// Dormand-Prince 5(4), as in Hairer's DOPRI5 (Solving ODEs I, table II.5.2, and the dense
/// output of section II.6): seven stages, the last at the solution (FSAL). Zeros where the
/// method has none (`a_72`, `e_2`, `d_2`).
pub const DORMAND_PRINCE_5: ExplicitTableau<7> = ExplicitTableau {
    c: [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0],
    a: [
        [0.0; 7],
        [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0, 0.0],
        [
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
            0.0,
            0.0,
        ],
        [
            35.0 / 384.0,
            0.0,
            500.0 / 1113.0,
            125.0 / 192.0,
            -2187.0 / 6784.0,
            11.0 / 84.0,
            0.0,
        ],
    ],
    e: [
        71.0 / 57600.0,
        0.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ],
    d: [
        -12715105075.0 / 11282082432.0,
        0.0,
        87487479700.0 / 32700410799.0,
        -10690763975.0 / 1880347072.0,
        701980252875.0 / 199316789632.0,
        -1453857185.0 / 822651844.0,
        69997945.0 / 29380423.0,
    ],
};

/// A Rosenbrock method in Hairer & Wanner's transformed variables `u_i` (Solving ODEs II,
/// (IV.7.25)): `W = I / (h gamma) - J`, `W u_i = f(y0 + sum_j a_ij u_j) + sum_j (c_ij / h) u_j`,
/// the solution `y0 + sum u_i`; and its dense output `y(t0 + th h) = (1 - th) y0 + th (y1 +
/// (1 - th) (d1 + th d2))` with `d_k = sum_j h_kj u_j`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RosenbrockTableau<const S: usize> {
    /// The diagonal `gamma`.
    pub gamma: f64,
    /// The stage weights `a_ij` of the transformed variables (below the diagonal).
    pub a: [[f64; S]; S],
    /// The coupling `c_ij` of the transformed variables (below the diagonal).
    pub c: [[f64; S]; S],
    /// The dense output's two rows `h_1j`, `h_2j` (Hairer's `H21..H25`, `H31..H35`).
    pub h: [[f64; S]; 2],
}

/// RODAS4 (Hairer's RODAS, method 1, Hairer & Wanner's RODAS4), six stages, the last two adding
/// `u5` (the embedded order-3 solution) and `u6` (the error estimate): `a` has rows for stages 2
/// to 5 (stage 6 starts from the embedded solution), `c` for stages 2 to 6.
pub const RODAS4: RosenbrockTableau<6> = RosenbrockTableau {
    gamma: 0.25,
    a: [
        [0.0; 6],
        [1.544, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            0.946_678_528_081_582_6,
            0.255_701_169_898_328_4,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            3.314_825_187_068_521,
            2.896_124_015_972_201,
            0.998_641_913_997_781_7,
            0.0,
            0.0,
            0.0,
        ],
        [
            1.221_224_509_226_641,
            6.019_134_481_288_629,
            12.537_083_329_320_87,
            -0.687_886_036_105_895,
            0.0,
            0.0,
        ],
        [0.0; 6],
    ],
    c: [
        [0.0; 6],
        [-5.6688, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            -2.430_093_356_833_875,
            -0.206_359_915_709_191_5,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            -0.107_352_905_815_137_5,
            -9.594_562_251_023_355,
            -20.470_286_148_096_16,
            0.0,
            0.0,
            0.0,
        ],
        [
            7.496_443_313_967_647,
            -10.246_804_314_643_52,
            -33.999_903_528_199_05,
            11.708_908_932_061_6,
            0.0,
            0.0,
        ],
        [
            8.083_246_795_921_522,
            -7.981_132_988_064_893,
            -31.521_594_328_743_71,
            16.319_305_431_231_36,
            -6.058_818_238_834_054,
            0.0,
        ],
    ],
    h: [
        [
            10.126_235_083_445_86,
            -7.487_995_877_610_167,
            -34.800_918_615_557_47,
            -7.992_771_707_568_823,
            1.025_137_723_295_662,
            0.0,
        ],
        [
            -0.676_280_339_280_125_3,
            6.087_714_651_680_015,
            16.430_843_208_924_78,
            24.767_225_114_183_86,
            -6.594_389_125_716_872,
            0.0,
        ],
    ],
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_explicit_stage_is_consistent_with_its_node() {
        // sum_j a_ij = c_i, the condition that makes every stage exact for f = 1.
        let t = DORMAND_PRINCE_5;
        for i in 0..7 {
            let row: f64 = t.a[i].iter().sum();
            assert!(
                (row - t.c[i]).abs() < 1e-14,
                "stage {i}: {row} vs {}",
                t.c[i]
            );
        }
        // The error weights sum to 0: both solutions are exact for f = 1.
        assert!(t.e.iter().sum::<f64>().abs() < 1e-15);
    }
}
