# core is header-only (random.hpp); the folder exists so its tests and future sources have a home.
