# A URDF fragment (urdf) for joint under parent link; time identifies the version.
# An empty urdf removes the joint.
time time
string link
string joint
string urdf
