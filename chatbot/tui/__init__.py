"""The Textual widgets, messages and styling of `semplan chat` (the app is chatbot/app.py)."""
