"""The URDF builder shared by the generated legged robots: XML fragments (box links, inertials, revolute joints), the
cylindrical body link and one coxa-femur-tibia-foot leg chain; byte-stable text."""

from __future__ import annotations

from dataclasses import dataclass

from legbots_cli.robots.legged.geometry import Links, Servo

Vec3 = tuple[float, float, float]


def num(v: float) -> str:
    """Fixed formatting so the generated file is byte-stable."""
    s = f"{v:.6f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def xyz(v: Vec3) -> str:
    """Three numbers separated by spaces."""
    return " ".join(num(c) for c in v)


def box_inertial(m: float, com: Vec3, size: Vec3) -> str:
    """The <inertial> of a solid box of mass m (kg) and size (m), centred at com."""
    sx, sy, sz = size
    ixx, iyy, izz = m * (sy**2 + sz**2) / 12, m * (sx**2 + sz**2) / 12, m * (sx**2 + sy**2) / 12
    return (
        f'    <inertial><origin xyz="{xyz(com)}" rpy="0 0 0"/><mass value="{num(m)}"/>'
        f'<inertia ixx="{ixx:.4e}" ixy="0" ixz="0" iyy="{iyy:.4e}" iyz="0" izz="{izz:.4e}"/></inertial>'
    )


def box(center: Vec3, size: Vec3, collide: bool) -> str:
    """A box <visual>, and the same <collision> when collide."""
    geo = f'<geometry><box size="{xyz(size)}"/></geometry>'
    org = f'<origin xyz="{xyz(center)}" rpy="0 0 0"/>'
    out = f"    <visual>{org}{geo}</visual>"
    if collide:
        out += f"\n    <collision>{org}{geo}</collision>"
    return out


def revolute_joint(
    name: str,
    parent: str,
    child: str,
    origin: Vec3,
    yaw: float,
    axis: str,
    lim_rad: tuple[float, float],
    effort_n_m: float,
    velocity_rad_s: float,
    damping_n_m_s: float,
) -> str:
    """A revolute <joint> with limits, servo effort/velocity and damping."""
    return (
        f'  <joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz(origin)}" rpy="0 0 {num(yaw)}"/><axis xyz="{axis}"/>'
        f'<limit lower="{num(lim_rad[0])}" upper="{num(lim_rad[1])}" effort="{num(effort_n_m)}" '
        f'velocity="{num(velocity_rad_s)}"/><dynamics damping="{num(damping_n_m_s)}" '
        f'friction="0"/></joint>'
    )


def cylinder_body_link(name: str, mass_kg: float, radius_m: float, bottom_z_m: float, top_z_m: float) -> list[str]:
    """The lines of a solid-cylinder base link (visual and collision) between bottom_z_m and top_z_m."""
    zc = (bottom_z_m + top_z_m) / 2.0
    hgt = top_z_m - bottom_z_m
    r = radius_m
    ixx = mass_kg * (3 * r**2 + hgt**2) / 12
    cyl = f'<geometry><cylinder radius="{num(r)}" length="{num(hgt)}"/></geometry>'
    org = f'<origin xyz="0 0 {num(zc)}" rpy="0 0 0"/>'
    return [
        f'  <link name="{name}">',
        (
            f'    <inertial>{org}<mass value="{num(mass_kg)}"/>'
            f'<inertia ixx="{ixx:.4e}" ixy="0" ixz="0" iyy="{ixx:.4e}" iyz="0" izz="{mass_kg * r**2 / 2:.4e}"/>'
            "</inertial>"
        ),
        f"    <visual>{org}{cyl}</visual>",
        f"    <collision>{org}{cyl}</collision>",
        "  </link>",
    ]


@dataclass(frozen=True)
class LegChain:
    """One leg's names and joints as the URDF builder draws it: a yaw joint at the hip, two pitch joints, a foot.

    `coxa_inertia_size` and `coxa_box_size` differ between the robots (the sea-star's coxa may be zero-length);
    the joint ranges are in radians.
    """

    base: str  # parent link of the hip joint
    suffix: str  # leg name appended to every link and joint ("1".."6", "FC", ...)
    joint_names: tuple[str, str, str]  # hip-yaw, femur and knee joint prefixes, e.g. ("coxa", "femur", "tibia")
    hip_xyz: Vec3  # hip-yaw axis in the base frame, m
    mount_rad: float  # yaw of the leg frame (the mount angle), rad
    ranges_rad: tuple[tuple[float, float], tuple[float, float], tuple[float, float]]
    coxa_inertia_size: Vec3
    coxa_box_size: Vec3
    plate_thickness_m: float


def leg_chain(leg: LegChain, links: Links, servo: Servo, damping_n_m_s: float, lengths: Vec3) -> list[str]:
    """The lines of one leg: coxa, femur, tibia links, their three revolute joints and the fixed foot sphere."""
    l0, l1, l2 = lengths
    w, th, lk, n = links.link_width_m, leg.plate_thickness_m, links, leg.suffix
    hip, femur, knee = (f"{j}_{n}" for j in leg.joint_names)
    tib_len = l2 - lk.foot_radius_m * 1.5  # the foot sphere is the tibia's lowest point

    def joint(name: str, parent: str, child: str, origin: Vec3, yaw: float, axis: str, lim: tuple[float, float]) -> str:
        return revolute_joint(
            name, parent, child, origin, yaw, axis, lim, servo.torque_n_m, servo.speed_rad_s, damping_n_m_s
        )

    foot_i = 0.4 * lk.foot_mass_kg * lk.foot_radius_m**2
    sphere = f'<geometry><sphere radius="{num(lk.foot_radius_m)}"/></geometry>'
    return [
        f'  <link name="coxa_{n}">',
        box_inertial(lk.coxa_mass_kg, (l0 / 2, 0, 0), leg.coxa_inertia_size),
        box((l0 / 2, 0, 0), leg.coxa_box_size, collide=False),
        "  </link>",
        joint(hip, leg.base, f"coxa_{n}", leg.hip_xyz, leg.mount_rad, "0 0 1", leg.ranges_rad[0]),
        f'  <link name="femur_{n}">',
        box_inertial(lk.femur_mass_kg, (lk.femur_com_fraction * l1, 0, 0), (l1, w, th)),
        box((l1 / 2, 0, 0), (l1, th, w), collide=True),
        "  </link>",
        joint(femur, f"coxa_{n}", f"femur_{n}", (l0, 0, 0), 0.0, "0 1 0", leg.ranges_rad[1]),
        f'  <link name="tibia_{n}">',
        box_inertial(lk.tibia_mass_kg, (l2 / 2, 0, 0), (l2, w, th)),
        box((tib_len / 2, 0, 0), (tib_len, th, w), collide=True),
        "  </link>",
        joint(knee, f"femur_{n}", f"tibia_{n}", (l1, 0, 0), 0.0, "0 1 0", leg.ranges_rad[2]),
        f'  <link name="foot_{n}">',
        f'    <contact><lateral_friction value="{num(lk.foot_friction)}"/></contact>',
        (
            f'    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{num(lk.foot_mass_kg)}"/>'
            f'<inertia ixx="{foot_i:.4e}" ixy="0" ixz="0" iyy="{foot_i:.4e}" iyz="0" izz="{foot_i:.4e}"/></inertial>'
        ),
        f"    <visual>{sphere}</visual>",
        f"    <collision>{sphere}</collision>",
        "  </link>",
        (
            f'  <joint name="foot_{n}" type="fixed"><parent link="tibia_{n}"/><child link="foot_{n}"/>'
            f'<origin xyz="{num(l2)} 0 0" rpy="0 0 0"/></joint>'
        ),
    ]
