"""The VLM client layer: one transport, key lookup, retry loop and transcript for every VLM call.

``OpenAIClient`` (``autosketch.vlm.openai_client``) and ``GeminiClient``
(``autosketch.vlm.gemini_client``) turn a :class:`VLMPrompt` into one request of their
wire protocol; :class:`VLMClient` retries, times out and records. The VLM critics
(``autosketch.critic``) and the vlm guide (``autosketch.guide.vlm``) are both built on
them. The SDKs are imported only when a client is made (``pip install 'autosketch[vlm]'``).
"""

from autosketch.vlm.client import Failure, VLMClient, VLMClientConfig
from autosketch.vlm.prompt import Exchange, VLMPrompt
from autosketch.vlm.spec import KINDS, parse_spec

__all__ = ["KINDS", "Exchange", "Failure", "VLMClient", "VLMClientConfig", "VLMPrompt", "parse_spec"]
