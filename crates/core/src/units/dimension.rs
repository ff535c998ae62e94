//! Physical dimensions as exponents of mass, length and time, and their names for people.

/// Exponents of mass, length and time: the only base dimensions a wave-impact scene needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Dim {
    pub mass: i8,
    pub length: i8,
    pub time: i8,
}

impl Dim {
    pub const NONE: Dim = Dim::new(0, 0, 0);
    pub const LENGTH: Dim = Dim::new(0, 1, 0);
    pub const TIME: Dim = Dim::new(0, 0, 1);
    pub const MASS: Dim = Dim::new(1, 0, 0);
    pub const SPEED: Dim = Dim::new(0, 1, -1);
    pub const ACCELERATION: Dim = Dim::new(0, 1, -2);
    pub const DENSITY: Dim = Dim::new(1, -3, 0);
    pub const DYNAMIC_VISCOSITY: Dim = Dim::new(1, -1, -1);
    pub const FORCE: Dim = Dim::new(1, 1, -2);
    pub const PRESSURE: Dim = Dim::new(1, -1, -2);

    pub const fn new(mass: i8, length: i8, time: i8) -> Self {
        Dim { mass, length, time }
    }

    /// The dimension of a product.
    pub fn times(self, o: Dim) -> Dim {
        Dim::new(self.mass + o.mass, self.length + o.length, self.time + o.time)
    }

    pub fn pow(self, p: i8) -> Dim {
        Dim::new(self.mass * p, self.length * p, self.time * p)
    }

    /// A name a person would use ("length", "density"), or the SI formula when there is none.
    pub fn name(self) -> String {
        const NAMED: [(Dim, &str); 13] = [
            (Dim::NONE, "a plain number"),
            (Dim::LENGTH, "a length"),
            (Dim::TIME, "a time"),
            (Dim::MASS, "a mass"),
            (Dim::SPEED, "a speed"),
            (Dim::ACCELERATION, "an acceleration"),
            (Dim::DENSITY, "a density"),
            (Dim::DYNAMIC_VISCOSITY, "a dynamic viscosity"),
            (Dim::FORCE, "a force"),
            (Dim::PRESSURE, "a pressure"),
            (Dim::new(0, 2, 0), "an area"),
            (Dim::new(0, 3, 0), "a volume"),
            (Dim::new(0, 2, -1), "a kinematic viscosity"),
        ];
        NAMED
            .iter()
            .find(|(d, _)| *d == self)
            .map(|(_, n)| n.to_string())
            .unwrap_or_else(|| format!("a quantity in {}", self.formula()))
    }

    /// The SI unit of a named dimension, for display ("m", "kg/m^3").
    pub fn si_symbol(self) -> &'static str {
        const SYMBOLS: [(Dim, &str); 10] = [
            (Dim::NONE, ""),
            (Dim::LENGTH, "m"),
            (Dim::TIME, "s"),
            (Dim::MASS, "kg"),
            (Dim::SPEED, "m/s"),
            (Dim::ACCELERATION, "m/s^2"),
            (Dim::DENSITY, "kg/m^3"),
            (Dim::DYNAMIC_VISCOSITY, "Pa*s"),
            (Dim::FORCE, "N"),
            (Dim::PRESSURE, "Pa"),
        ];
        SYMBOLS.iter().find(|(d, _)| *d == self).map_or("(SI)", |(_, s)| s)
    }

    /// A unit to suggest for this dimension in a hint.
    pub fn example_unit(self) -> &'static str {
        match self {
            d if d == Dim::LENGTH => "mm or m",
            d if d == Dim::TIME => "s or ms",
            _ => self.si_symbol(),
        }
    }

    fn formula(self) -> String {
        let parts: Vec<String> = [("kg", self.mass), ("m", self.length), ("s", self.time)]
            .iter()
            .filter(|(_, e)| *e != 0)
            .map(|(s, e)| if *e == 1 { s.to_string() } else { format!("{s}^{e}") })
            .collect();
        parts.join(" ")
    }
}
