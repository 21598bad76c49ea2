# Several analog I/O states, by name.
string[] names
AnalogIOState[] states
