//! The universal ("fat") Mach-O file of `binaries/darwin64`: one file holding the x86_64 and
//! the arm64 build, which every macOS importer loads whichever the machine is (fmpy looks in
//! darwin64 on Apple Silicon too). The format is Apple's `<mach-o/fat.h>`: a big-endian
//! header, one `fat_arch` record per slice, the slices at page-aligned offsets, as
//! `lipo -create` writes it.

const FAT_MAGIC: u32 = 0xcafe_babe;
/// Slices start on 16 KiB boundaries (arm64's page size; lipo's alignment for both).
const ALIGN_LOG2: u32 = 14;

/// The universal file of `slices` (thin 64-bit Mach-O files, one per architecture).
pub fn universal(slices: &[Vec<u8>]) -> Result<Vec<u8>, String> {
    let align = 1usize << ALIGN_LOG2;
    let header_len = 8 + 20 * slices.len();
    let mut offset = header_len.next_multiple_of(align);
    let mut head = Vec::with_capacity(header_len);
    head.extend(FAT_MAGIC.to_be_bytes());
    head.extend((slices.len() as u32).to_be_bytes());
    let mut offsets = Vec::new();
    for slice in slices {
        let (cpu_type, cpu_subtype) = cpu(slice)?;
        let size = u32::try_from(slice.len()).map_err(|_| "a slice over 4 GiB")?;
        let at = u32::try_from(offset).map_err(|_| "a universal file over 4 GiB")?;
        for field in [cpu_type, cpu_subtype, at, size, ALIGN_LOG2] {
            head.extend(field.to_be_bytes());
        }
        offsets.push(offset);
        offset = (offset + slice.len()).next_multiple_of(align);
    }
    let mut file = head;
    for (slice, at) in slices.iter().zip(offsets) {
        file.resize(at, 0);
        file.extend_from_slice(slice);
    }
    Ok(file)
}

/// The CPU type and subtype of a thin, little-endian 64-bit Mach-O file.
fn cpu(slice: &[u8]) -> Result<(u32, u32), String> {
    let word = |at: usize| {
        slice
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes(b.try_into().unwrap()))
    };
    match (word(0), word(4), word(8)) {
        (Some(0xfeed_facf), Some(cpu_type), Some(cpu_subtype)) => Ok((cpu_type, cpu_subtype)),
        _ => Err("not a thin 64-bit Mach-O file".to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use object::read::macho::{FatArch, MachOFatFile32};

    fn thin(cpu_type: u32, len: usize) -> Vec<u8> {
        let mut data = vec![0xab; len];
        data[..4].copy_from_slice(&0xfeed_facfu32.to_le_bytes());
        data[4..8].copy_from_slice(&cpu_type.to_le_bytes());
        data[8..12].copy_from_slice(&3u32.to_le_bytes());
        data
    }

    #[test]
    fn the_universal_file_holds_each_slice_whole_at_an_aligned_offset() {
        let (x86, arm) = (thin(0x0100_0007, 20_000), thin(0x0100_000c, 5_000));
        let file = universal(&[x86.clone(), arm.clone()]).unwrap();
        let fat = MachOFatFile32::parse(&*file).unwrap();
        let arches = fat.arches();
        assert_eq!(arches.len(), 2);
        for (arch, slice) in arches.iter().zip([&x86, &arm]) {
            assert_eq!(arch.offset() % (1 << ALIGN_LOG2), 0);
            assert_eq!(arch.data(&*file).unwrap(), &slice[..]);
            assert_eq!(
                arch.cputype(),
                u32::from_le_bytes(slice[4..8].try_into().unwrap())
            );
        }
    }

    #[test]
    fn a_slice_that_is_not_a_thin_mach_o_file_is_refused() {
        assert!(universal(&[b"\x7fELF and more bytes".to_vec()]).is_err());
    }
}
