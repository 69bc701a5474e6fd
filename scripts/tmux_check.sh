#!/usr/bin/env bash
# A manual check that the chat works in a real terminal: it runs the chat in a detached
# tmux session, types into it with send-keys, reads the screen with capture-pane, and
# says PASS or FAIL for each step (exit status 1 if any failed). Not part of pytest.
#
#   scripts/tmux_check.sh                    # semplan chat --rerun off
#   SEMPLAN_CHAT_CMD="python tests/tui/scripted_chat.py" scripts/tmux_check.sh
#   SEMPLAN_CHECK_COMMAND="bring me a coke" scripts/tmux_check.sh
#
# Needs tmux (apt-get install -y tmux). The first-screen time it prints includes
# Python's start and every import, as a person waits for it.
set -u
cd "$(dirname "$0")/.."
[ -f .venv/bin/activate ] && . .venv/bin/activate

CMD="${SEMPLAN_CHAT_CMD:-semplan chat --rerun off}"
ROBOT_COMMAND="${SEMPLAN_CHECK_COMMAND:-go to the kitchen}"
SESSION="semplan-check-$$"
WIDTH=110
HEIGHT=32
failures=0

command -v tmux >/dev/null || { echo "FAIL tmux is not installed"; exit 1; }

screen() { tmux capture-pane -p -t "$SESSION"; }

# wait_for TEXT SECONDS: poll the screen until TEXT shows; return 1 on timeout.
wait_for() {
    local deadline=$(( $(date +%s%N) + ${2} * 1000000000 ))
    until screen | grep -qF -- "$1"; do
        [ "$(date +%s%N)" -gt "$deadline" ] && return 1
        # the chat ended: what is not on the screen now never will be
        if screen | grep -qF "[chat exited with status"; then
            screen | grep -qF -- "$1"; return
        fi
        sleep 0.05
    done
}

check() {  # check NAME TEXT SECONDS
    if wait_for "$2" "$3"; then echo "PASS $1"; else
        echo "FAIL $1 (no \"$2\" on screen):"; screen | sed 's/^/    | /'; failures=$((failures + 1)); fi
}

cleanup() { tmux kill-session -t "$SESSION" 2>/dev/null; }
trap cleanup EXIT

start=$(date +%s%N)
tmux new-session -d -s "$SESSION" -x "$WIDTH" -y "$HEIGHT" \
    "$CMD; echo \"[chat exited with status \$?]\"; sleep 60"
if wait_for "Tell the robot" 10; then
    echo "PASS first screen in $(( ($(date +%s%N) - start) / 1000000 )) ms (target < 3000 ms)"
else
    echo "FAIL first screen did not appear in 10 s:"; screen | sed 's/^/    | /'; exit 1
fi

tmux send-keys -t "$SESSION" -l "/help"; tmux send-keys -t "$SESSION" Enter
check "/help lists the commands" "/save FILE" 5

tmux send-keys -t "$SESSION" -l "$ROBOT_COMMAND"; tmux send-keys -t "$SESSION" Enter
check "a typed command is echoed" "you: $ROBOT_COMMAND" 5
check "the robot answers" "robot:" 30

# A bracketed paste, as a terminal sends one: a bell, a tab and a line break in it.
tmux set-buffer -b semplan-check $'bell\x07 in\ta\npaste'
tmux paste-buffer -p -d -b semplan-check -t "$SESSION"; tmux send-keys -t "$SESSION" Enter
check "a pasted line loses its control characters" "you: bell in a paste" 5

tmux send-keys -t "$SESSION" F2
sleep 0.5
if screen | grep -qF "─ Plan ─"; then
    echo "FAIL F2 hides the plan panel"; failures=$((failures + 1))
else echo "PASS F2 hides the plan panel"; fi
tmux send-keys -t "$SESSION" F2
check "F2 shows the plan panel again" "─ Plan ─" 5

tmux send-keys -t "$SESSION" C-q
check "ctrl+q stops the robot and leaves" "[chat exited with status 0]" 20

echo "--- last screen ---"; screen | sed 's/^/    | /'
[ "$failures" -eq 0 ] && echo "tmux check: all passed" || echo "tmux check: $failures failed"
[ "$failures" -eq 0 ]
