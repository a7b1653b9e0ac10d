//! The film model and the pressure map: [`choice`] (the film model chosen, URL `film`),
//! [`pressure`] (the operating point on the drawn curve, the newest-only field request
//! slot, the map's texts) and [`update`] (its field requests and hover).

pub mod choice;
pub mod pressure;
pub mod scene;
pub mod update;
