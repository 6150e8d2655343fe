"""An env's keywords checked (unknown: TypeError with did-you-mean; bad value: ValueError) and its own TimeLimit."""

from __future__ import annotations

import difflib
import inspect
from collections.abc import Mapping
from typing import Any, TypeVar

import gymnasium as gym
from pydantic import BaseModel, ValidationError

M = TypeVar("M", bound=BaseModel)


def env_keywords(env_cls: type) -> list[str]:
    """The named keyword arguments of an env's constructor (its own: actions, reward, render_mode, ...)."""
    sig = inspect.signature(env_cls)
    return [n for n, p in sig.parameters.items() if p.kind is inspect.Parameter.POSITIONAL_OR_KEYWORD]


def unknown_keyword(env: str, key: str, valid: list[str]) -> TypeError:
    """The TypeError of a keyword the env does not take: the nearest valid keyword (difflib) and all of them."""
    near = difflib.get_close_matches(key, valid, n=1)
    hint = f"; did you mean {near[0]!r}?" if near else ""
    return TypeError(f"{env}: unknown keyword {key!r}{hint} (valid: {', '.join(valid)})")


def task_params(env_cls: type, model: type[M], given: Mapping[str, Any]) -> M:
    """`model(**given)`, the env's task parameters, or a TypeError (unknown keyword, with did-you-mean) or a
    ValueError (a bad value: 'field: what pydantic says', every bad field) naming the env."""
    name = env_cls.__name__
    valid = env_keywords(env_cls) + [k for k in model.model_fields if k not in env_keywords(env_cls)]
    for key in given:
        if key not in model.model_fields:
            raise unknown_keyword(name, key, valid)
    try:
        return model(**given)
    except ValidationError as e:
        parts = [f"{'.'.join(str(x) for x in err['loc']) or 'parameters'}: {err['msg']}" for err in e.errors()]
        raise ValueError(f"{name}: {'; '.join(parts)}") from None


def time_limited(env: gym.Env, max_episode_steps: int) -> gym.Env:
    """The env in gymnasium's TimeLimit at `max_episode_steps` (the env never truncates itself): what
    `gymnasium.make` returns for an env whose episode length follows its own `timeout_s`."""
    return gym.wrappers.TimeLimit(env, max_episode_steps)
