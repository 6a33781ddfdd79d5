/**
 * A number in JavaScript's shortest round-trip form, as String() writes it, and -0 as "-0" (String() drops the
 * sign).
 *
 * String() of a fractional double is slow (a few hundred ns), and files hold millions of numbers, most of them
 * whole frames or values typed with a few decimals. Those take a fast path: a value equal to m / 1000 for a whole m
 * is written as m with the decimal point put in. That is the shortest form, because two decimals of at most three
 * places differ by 0.001, far more than the spacing of doubles below 1e12, so no other such decimal reads back to
 * the same double; and m / 1000 is the double nearest to that decimal, as reading it gives.
 */
export function formatNumber(value: number): string {
  if (Number.isInteger(value)) {
    if (value === 0) return 1 / value < 0 ? '-0' : '0';
    if (Math.abs(value) < 1e21) return String(value);
  }
  const magnitude = Math.abs(value);
  if (magnitude >= 1e-3 && magnitude < 1e12) {
    const thousandths = Math.round(value * 1000);
    if (thousandths / 1000 === value) return insertDecimalPoint(thousandths);
  }
  return String(value);
}

/** Writes thousandths / 1000 without trailing zeros; thousandths is whole and not a multiple of 1000. */
function insertDecimalPoint(thousandths: number): string {
  const negative = thousandths < 0;
  let digits = String(negative ? -thousandths : thousandths);
  let places = 3;
  while (digits.charCodeAt(digits.length - 1) === 0x30) {
    digits = digits.slice(0, -1);
    places--;
  }
  if (digits.length <= places) digits = '0'.repeat(places - digits.length + 1) + digits;
  const text = `${digits.slice(0, digits.length - places)}.${digits.slice(digits.length - places)}`;
  return negative ? `-${text}` : text;
}

