"""The compat baxter_core_msgs types have the md5sums of the real Baxter SDK 1.2.0 types
(ARCHITECTURE.md's table), so that Baxter tools and the stand-in interoperate. Computed
from the .msg/.srv files with genmsg (as message generation does), independent of which
baxter_core_msgs the workspace builds."""
import os

import genmsg
import genmsg.gentools
import genmsg.msg_loader
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
COMPAT = os.path.join(HERE, "..", "..", "compat", "baxter_core_msgs")

# ARCHITECTURE.md, "Baxter SDK interface": the md5sums ROS computes for the real types.
EXPECTED = {
    "JointCommand": "19bfec8434dd568ab3c633d187c36f2e",
    "HeadPanCommand": "23b8a3f4b7ee9de7099d029e57660a8c",
    "HeadState": "71c43b264307205358e7e49be5601348",
    "AssemblyState": "356d9dd237ce73b2667da9235f541933",
    "NavigatorState": "680d121a1f16a32647298b292492fffd",
    "DigitalIOState": "29d0be3859dae81a66b28f167ecec98c",
    "CameraSettings": "d133bef4a3bd9a6e490a5dc91d20f429",
    "OpenCamera": "73eacff63d5f9cca2d986614515a5c8c",
    "CloseCamera": "1067b4a7f008fe1ff4bd9668312773fd",
    "ListCameras": "855b31192ab61744e7deb992d94db7ff",
}


def md5(name):
    context = genmsg.MsgContext.create_default()
    search = {"baxter_core_msgs": [os.path.join(COMPAT, "msg")]}
    srv = os.path.join(COMPAT, "srv", name + ".srv")
    if os.path.exists(srv):
        spec = genmsg.msg_loader.load_srv_from_file(context, srv, "baxter_core_msgs/" + name)
    else:
        spec = genmsg.msg_loader.load_msg_by_type(context, "baxter_core_msgs/" + name, search)
    genmsg.msg_loader.load_depends(context, spec, search)
    return genmsg.gentools.compute_md5(context, spec)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_compat_type_md5_matches_baxter(name):
    assert md5(name) == EXPECTED[name]


def test_every_compat_type_is_checked():
    files = os.listdir(os.path.join(COMPAT, "msg")) + os.listdir(os.path.join(COMPAT, "srv"))
    names = {os.path.splitext(f)[0] for f in files}
    # CameraControl has no md5 of its own in the table; it is checked through CameraSettings.
    assert names - {"CameraControl"} == set(EXPECTED)
