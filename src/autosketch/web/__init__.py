"""``autosketch serve``: a co-drawing web app (FastAPI, SSE progress) over the front door.

``create_app(ServerSettings(...))`` is the app; its page is ``static/``. Needs the
``web`` extra (``pip install -e '.[web]'``).
"""
