//! The sequential DEM loop: state, neighbour search, integration, walls and servo.
