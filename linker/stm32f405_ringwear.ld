/*
 * ringwear linker script for an STM32F405-class Cortex-M4F
 * (1 MiB flash at 0x08000000: code in sectors 0..10, the calibration in
 * sector 11; 128 KiB SRAM at 0x20000000; the 64 KiB CCM RAM is not used).
 *
 * Budgets (overridable with --defsym, e.g. for test images):
 *   RW_FLASH_BUDGET  flash used by vectors + code + rodata + .data image
 *   RW_RAM_BUDGET    .data + .bss + stack
 *   RW_STACK_SIZE    the stack reserved after .bss (the worst-case call
 *                    chain from -fstack-usage must fit; see make arm)
 * A budget overrun fails the link with a message naming the budget.
 */
RW_FLASH_BUDGET = DEFINED(RW_FLASH_BUDGET) ? RW_FLASH_BUDGET : 128K;
RW_RAM_BUDGET   = DEFINED(RW_RAM_BUDGET)   ? RW_RAM_BUDGET   : 32K;
RW_STACK_SIZE   = DEFINED(RW_STACK_SIZE)   ? RW_STACK_SIZE   : 4K;

/* RW_CODE_FLASH: the code's flash below the calibration sector (896 KiB); the unit-test image, which
 * reads no calibration section, takes the whole 1 MiB (--defsym=RW_CODE_FLASH=1024K: its CAL region
 * then lies past the chip and holds nothing) */
RW_CODE_FLASH = DEFINED(RW_CODE_FLASH) ? RW_CODE_FLASH : 896K;
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = RW_CODE_FLASH
    CAL   (r)   : ORIGIN = 0x08000000 + RW_CODE_FLASH, LENGTH = 128K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

/* The calibration section: flash sector 11 (128 KiB at 0x080E0000, RM0090 Table 5), its own erase
 * unit, written separately from the code (a calibration image of `ringsim calgen`, flashed as
 * build/arm/ringwear_cal.hex; docs/CALIBRATION.md).  The code links nothing into it: it reads the
 * image there at power-on through rw_cal_img_check (rw_ld_cal_start, rw_ld_cal_size). */
rw_ld_cal_start = ORIGIN(CAL);
rw_ld_cal_size = LENGTH(CAL);

ENTRY(rw_reset_handler)

SECTIONS
{
    .isr_vector : ALIGN(4)
    {
        KEEP(*(.isr_vector))
    } > FLASH

    .text : ALIGN(4)
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx : ALIGN(4)
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    rw_ld_sidata = LOADADDR(.data);

    .data : ALIGN(4)
    {
        rw_ld_sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        rw_ld_edata = .;
    } > RAM AT > FLASH

    .bss (NOLOAD) : ALIGN(4)
    {
        rw_ld_sbss = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        rw_ld_ebss = .;
    } > RAM

    .stack (NOLOAD) : ALIGN(8)
    {
        rw_ld_sstack = .;
        . = . + RW_STACK_SIZE;
        rw_ld_estack = .;
    } > RAM

    /DISCARD/ :
    {
        *(.comment) *(.ARM.attributes.discard)
    }
}

rw_ld_flash_used = (LOADADDR(.data) + SIZEOF(.data)) - ORIGIN(FLASH);
rw_ld_ram_used = rw_ld_estack - ORIGIN(RAM);

ASSERT(rw_ld_flash_used <= RW_FLASH_BUDGET,
       "ringwear: FLASH budget exceeded (vectors + .text + .rodata + .data image > RW_FLASH_BUDGET)")
ASSERT(rw_ld_ram_used <= RW_RAM_BUDGET,
       "ringwear: RAM budget exceeded (.data + .bss + stack > RW_RAM_BUDGET)")
