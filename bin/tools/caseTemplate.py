"""Shared by the tutorials that build their runs from a template/ folder.

instantiate(template, dst, subs): copy the folder template to dst (replacing
any earlier dst) and replace every key of subs (e.g. "@U@") by its value in
every file.
"""
import shutil


def instantiate(template, dst, subs):
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(template, dst)
    for f in dst.rglob("*"):
        if f.is_file():
            text = f.read_text()
            for key, value in subs.items():
                text = text.replace(key, value)
            f.write_text(text)
