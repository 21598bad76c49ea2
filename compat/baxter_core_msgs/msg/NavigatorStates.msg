# Several navigator states, by name.
string[] names
NavigatorState[] states
