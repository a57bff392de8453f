"""The front ends, one module each, sharing one line reader, one echo, one output style
(render.Style.from_env), one width rule (wrap.output_width) and one safe_handle (common.py):

- repl:     the interactive prompt (prompt-toolkit) on a terminal
- text:     piped scripts and one-shot `-c` lines, answered as text
- json:     one Turn JSON object per input line
- voice:    push-to-talk speech input
- realtime: the arm moves while you talk (piped timeline or live prompt)
"""
