# Several assembly states, by name.
string[] names
AssemblyState[] states
