# Several digital I/O states, by name.
string[] names
DigitalIOState[] states
