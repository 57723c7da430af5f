#!/usr/bin/env bash
# make-keys.sh: the DDS-Security keys and documents of a scenario's cluster (docs/security.md).
#
#   deploy/security/make-keys.sh [--force] [--days N] [--ca-days N] [--domains ID|MIN-MAX]
#                                [--contract PATH] SCENARIO OUTDIR
#
# Writes into OUTDIR (made in a temporary directory beside it and renamed when complete, so a
# failure leaves nothing behind):
#   private/ca.key                 the CA's private key (0600): keep it off the hosts, offline
#   ca/identity_ca.pem             the CA certificate that vouches for identities
#   ca/permissions_ca.pem          the CA certificate that signs governance and permissions (the same CA)
#   governance.xml, governance.p7s the governance document, and signed (S/MIME, what Fast DDS reads)
#   argus-<agent>/key.pem          each agent's ECDSA P-256 private key (0600)
#   argus-<agent>/cert.pem         its certificate, subject /O=Argus/CN=argus-<agent>, signed by the CA
#   argus-<agent>/permissions.xml, permissions.p7s   its permissions, and signed
# for every agent any system of SCENARIO runs (argus-contract --agents): world, tracker,
# coordinator, every sensor, referee, judge, fusion. The documents come from the wire contract
# (argus-contract --governance / --permissions), never from a hand-written list.
#
# Run again on a complete set for the same scenario, it does nothing; on anything else in OUTDIR
# it refuses. --force remakes everything, CA included: every host then needs the new files.
# Exit status: 0 made or already there; 1 a tool failed; 2 bad arguments or OUTDIR in the way.

set -euo pipefail

usage() { sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; }
fail() { echo "make-keys.sh: $1" >&2; exit "${2:-1}"; }

force=0 days=365 ca_days=1825 domains="0-232" contract="${ARGUS_CONTRACT:-}"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --force) force=1; shift ;;
    --days) days="$2"; shift 2 ;;
    --ca-days) ca_days="$2"; shift 2 ;;
    --domains) domains="$2"; shift 2 ;;
    --contract) contract="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    --*) usage >&2; fail "unknown option $1" 2 ;;
    *) break ;;
  esac
done
[[ $# -eq 2 ]] || { usage >&2; fail "needs SCENARIO and OUTDIR" 2; }
scenario="$1" out="$2"
[[ -f "$scenario" ]] || fail "no scenario file $scenario" 2
[[ "$days" =~ ^[1-9][0-9]*$ && "$ca_days" =~ ^[1-9][0-9]*$ ]] || fail "--days and --ca-days take a positive number of days" 2
(( ca_days >= days )) || fail "--ca-days ($ca_days) must be at least --days ($days): a certificate outliving its CA is refused" 2
command -v openssl >/dev/null || fail "openssl is not installed (Debian: apt-get install openssl)"

# argus-contract: --contract, $ARGUS_CONTRACT, the repository's build, or the PATH.
if [[ -z "$contract" ]]; then
  here="$(cd "$(dirname "$0")" && pwd)"
  if [[ -x "$here/../../build/tools/argus-contract" ]]; then contract="$here/../../build/tools/argus-contract"
  else contract="$(command -v argus-contract || true)"; fi
fi
[[ -n "$contract" && -x "$contract" ]] || fail "argus-contract not found: build it (./tools/build.sh) or pass --contract PATH" 2

agents_file="$(mktemp)"
work="$(mktemp -d)"
staging=""
trap 'rm -rf "$agents_file" "$work" ${staging:+"$staging"}' EXIT
"$contract" --agents --scenario "$scenario" > "$agents_file" || fail "argus-contract could not read $scenario" 2
scenario_name="$(sed -n "s/^name:[[:space:]]*[\"']\{0,1\}\([^\"'[:space:]#]*\).*/\1/p" "$scenario" | head -n 1)"

# True when OUTDIR already holds every file of this scenario's set.
complete() {
  [[ -f "$out/.argus-keys" ]] && grep -qx "scenario: $scenario_name" "$out/.argus-keys" || return 1
  for f in private/ca.key ca/identity_ca.pem ca/permissions_ca.pem governance.p7s; do [[ -f "$out/$f" ]] || return 1; done
  while read -r name _; do
    for f in key.pem cert.pem permissions.p7s; do [[ -f "$out/$name/$f" ]] || return 1; done
  done < "$agents_file"
}

if [[ -e "$out" && -n "$(ls -A "$out" 2>/dev/null)" ]]; then
  if (( ! force )); then
    if complete; then echo "make-keys.sh: $out already holds the keys of $scenario_name; nothing done (--force remakes them)"; exit 0; fi
    fail "$out is not empty and is not a complete key set of $scenario_name; refusing to overwrite (--force remakes it)" 2
  fi
  [[ -f "$out/.argus-keys" ]] || fail "--force: $out was not made by make-keys.sh (no .argus-keys); remove it yourself" 2
fi

# Everything is made in $staging and renamed to $out at the end.
mkdir -p "$(dirname "$out")"
staging="$(mktemp -d "$(dirname "$out")/.make-keys.XXXXXX")"
umask 077
mkdir -p "$staging/private" "$staging/ca"
chmod 755 "$staging" "$staging/ca"

# A configuration of our own, so that the system's openssl.cnf cannot change what we make.
cat > "$work/openssl.cnf" <<'EOF'
[req]
distinguished_name = subject
string_mask = utf8only
utf8 = yes
prompt = no
[subject]
O = Argus
[ca_ext]
basicConstraints = critical, CA:TRUE, pathlen:0
# digitalSignature: the CA signs the governance and permissions documents itself, and
# PKCS7_verify (Fast DDS's check of them) refuses a signer without it.
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
[agent_ext]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF
ossl() { openssl "$@" 2> "$work/openssl.err" || { cat "$work/openssl.err" >&2; fail "openssl $1 failed"; }; }
new_key() { ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1"; chmod 600 "$1"; }
serial() { echo "0x$(openssl rand -hex 16)"; }

# The CA: one for identities and permissions both (docs/security.md says why one is enough).
new_key "$staging/private/ca.key"
ossl req -config "$work/openssl.cnf" -new -x509 -sha256 -key "$staging/private/ca.key" -subj "/O=Argus/CN=Argus CA $scenario_name" \
  -days "$ca_days" -set_serial "$(serial)" -extensions ca_ext -out "$staging/ca/identity_ca.pem"
cp "$staging/ca/identity_ca.pem" "$staging/ca/permissions_ca.pem"
chmod 644 "$staging/ca/identity_ca.pem" "$staging/ca/permissions_ca.pem"

sign() {  # XML P7S: S/MIME clear-signed with -text, which Fast DDS verifies with PKCS7_TEXT
  ossl smime -sign -text -md sha256 -in "$1" -out "$2" -signer "$staging/ca/permissions_ca.pem" -inkey "$staging/private/ca.key"
  ossl smime -verify -text -in "$2" -CAfile "$staging/ca/permissions_ca.pem" -out /dev/null
  chmod 644 "$1" "$2"
}

"$contract" --governance --domains "$domains" > "$staging/governance.xml"
sign "$staging/governance.xml" "$staging/governance.p7s"

# Permissions from a day before now (a host whose clock or time zone lags must not find them not
# yet valid) until the certificate expires; UTC.
not_before="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"
while read -r name subject; do
  dir="$staging/$name"
  mkdir -p "$dir"
  chmod 755 "$dir"
  new_key "$dir/key.pem"
  ossl req -config "$work/openssl.cnf" -new -sha256 -key "$dir/key.pem" -subj "$subject" -out "$work/$name.csr"
  ossl x509 -req -sha256 -in "$work/$name.csr" -CA "$staging/ca/identity_ca.pem" -CAkey "$staging/private/ca.key" \
    -set_serial "$(serial)" -days "$days" -extfile "$work/openssl.cnf" -extensions agent_ext -out "$dir/cert.pem"
  chmod 644 "$dir/cert.pem"
  ossl verify -CAfile "$staging/ca/identity_ca.pem" "$dir/cert.pem" > /dev/null
  "$contract" --permissions "$name" --scenario "$scenario" --domains "$domains" \
    --not-before "$not_before" --not-after "$not_after" > "$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
done < "$agents_file"

printf 'scenario: %s\nmade: %s\nagents: %s\n' "$scenario_name" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" \
  "$(cut -d' ' -f1 "$agents_file" | tr '\n' ' ')" > "$staging/.argus-keys"
chmod 644 "$staging/.argus-keys"
if [[ -e "$out" ]]; then rm -rf -- "$out"; fi  # only with --force (checked above)
mv -- "$staging" "$out"
staging=""
echo "make-keys.sh: keys of $(wc -l < "$agents_file") agents of $scenario_name in $out (valid $days days; CA $ca_days days)"
