"""URDF XML fragments shared by the generated robots (box links, inertials, revolute joints), byte-stable."""

from __future__ import annotations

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
