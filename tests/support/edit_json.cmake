# Writes a copy of the JSON file IN to OUT with one member set: MEMBER is the ;-list path to it
# (object keys and array indices), VALUE its new JSON text. For tests that feed programs a file
# edited by hand.
#   cmake -DIN=plan.json -DOUT=edited.json "-DMEMBER=subtasks;1;joint_path;5;0" -DVALUE=1e300 -P edit_json.cmake
file(READ "${IN}" json)
string(JSON json SET "${json}" ${MEMBER} "${VALUE}")
file(WRITE "${OUT}" "${json}")
